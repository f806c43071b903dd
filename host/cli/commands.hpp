// The vkrt subcommands; each returns the process exit code.
#pragma once
#include <chrono>

#include "cli/options.hpp"

namespace vkrt::cli {

// What each command accepts (its --help).
Command info_command();
Command render_command();
Command trace_command();
Command export_triangles_command();
Command build_stats_command();
Command bench_sort_command();
Command rays_command();
Command compare_command();
Command bench_command();
Command view_command();
// Every command's Command, in `vkrt help` order (main.cpp's table follows it).
std::vector<Command> all_commands();

int run_info(int argc, char** argv);
int run_render(int argc, char** argv);
int run_trace(int argc, char** argv);
int run_export_triangles(int argc, char** argv);
int run_build_stats(int argc, char** argv);
int run_bench_sort(int argc, char** argv);
int run_compare(int argc, char** argv);
int run_bench(int argc, char** argv);
int run_rays(int argc, char** argv);
// `start`: when the process started, for the viewer's time to first image.
int run_view(int argc, char** argv, std::chrono::steady_clock::time_point start);

}  // namespace vkrt::cli
