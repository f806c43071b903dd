// The vkrt subcommands; each returns the process exit code.
#pragma once
#include <chrono>

namespace vkrt::cli {

int run_info(int argc, char** argv);
int run_render(int argc, char** argv);
int run_trace(int argc, char** argv);
int run_export_triangles(int argc, char** argv);
int run_build_stats(int argc, char** argv);
int run_bench_sort(int argc, char** argv);
int run_compare(int argc, char** argv);
int run_bench(int argc, char** argv);
// `start`: when the process started, for the viewer's time to first image.
int run_view(int argc, char** argv, std::chrono::steady_clock::time_point start);

}  // namespace vkrt::cli
