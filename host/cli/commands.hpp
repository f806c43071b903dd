// The vkrt subcommands; each returns the process exit code.
#pragma once

namespace vkrt::cli {

int run_info(int argc, char** argv);
int run_render(int argc, char** argv);
int run_trace(int argc, char** argv);
int run_export_triangles(int argc, char** argv);
int run_build_stats(int argc, char** argv);
int run_bench_sort(int argc, char** argv);
int run_compare(int argc, char** argv);
int run_bench(int argc, char** argv);

}  // namespace vkrt::cli
