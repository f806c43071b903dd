// vkrt: GPU compute ray tracer on Vulkan. `vkrt help` lists the commands,
// `vkrt CMD --help` (or `vkrt help CMD`) one command's options.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "cli/version.hpp"
#include "util/nearest_name.hpp"
#include "io/output_path.hpp"
#include "vk/device_info.hpp"
#include "vk/instance.hpp"
#include "vk/vk_check.hpp"

namespace {

using namespace vkrt::cli;

const auto g_process_start = std::chrono::steady_clock::now();

struct Entry {
  Command (*spec)();
  int (*run)(int, char**);
};

int run_view_now(int argc, char** argv) { return run_view(argc, argv, g_process_start); }

const Entry COMMANDS[] = {
    {info_command, run_info},
    {render_command, run_render},
    {view_command, run_view_now},
    {compare_command, run_compare},
    {trace_command, run_trace},
    {rays_command, run_rays},
    {export_triangles_command, run_export_triangles},
    {build_stats_command, run_build_stats},
    {bench_command, run_bench},
    {bench_sort_command, run_bench_sort},
};

// "vkrt: unknown command 'x' (did you mean y? …)".
void print_unknown_command(const std::string& name) {
  std::vector<std::string> names;
  for (const Entry& e : COMMANDS) names.push_back(e.spec().name);
  std::fprintf(stderr, "vkrt: %s\n", vkrt::unknown_name_message("command", name, names).c_str());
}

const Entry* find(const std::string& name) {
  for (const Entry& e : COMMANDS)
    if (e.spec().name == name) return &e;
  return nullptr;
}

void print_usage(std::FILE* to) {
  std::fprintf(to, "usage: vkrt COMMAND [options]   (vkrt COMMAND --help: its options and their defaults)\n");
  std::fprintf(to, "commands:\n");
  for (const Entry& e : COMMANDS) {
    Command c = e.spec();
    std::fprintf(to, "  %-17s %s\n", c.name.c_str(), c.summary.c_str());
  }
  std::fprintf(to, "  %-17s %s\n", "help [COMMAND]", "This list, or COMMAND's options.");
  std::fprintf(to, "  %-17s %s\n", "--version", "Version, git revision and the Vulkan device vkrt would use.");
  std::fprintf(to, "exit codes: 0 ok, 1 error (a bad option included), 2 no or unknown command, 3 Vulkan validation\n"
                  "messages, 4 GPU fault (device lost, or work not done within VKRT_FENCE_TIMEOUT_S), 5 no display (view),\n"
                  "6 out of memory (host or device), 130/143 render stopped by SIGINT/SIGTERM (the image so far written)\n");
}

// The version, the revision and the device a command would pick (or why none).
int print_version() {
  std::printf("vkrt %s (git %s)\n", VERSION, GIT_REVISION);
  try {
    vkrt::Instance instance(false);
    std::vector<vkrt::DeviceInfo> devices;
    auto handles = instance.physical_devices();
    for (uint32_t i = 0; i < handles.size(); ++i) devices.push_back(vkrt::describe_device(handles[i], i));
    vkrt::DeviceInfo d = vkrt::select_device(devices, "");
    std::printf("device: [%u] %s (%s %s, Vulkan %s)\n", d.index, d.name.c_str(), d.driver_name.c_str(),
                d.driver_info.c_str(), d.api_version.c_str());
  } catch (const std::exception& e) {
    std::printf("device: none usable (%s)\n", e.what());
  }
  return 0;
}

int run(const Entry& entry, const std::string& command, int argc, char** argv) {
  try {
    return entry.run(argc, argv);
  } catch (const vkrt::DeviceFault& e) {  // the device, not the input: its own exit code
    std::cerr << "vkrt " << command << ": error: " << e.what() << "\n";
    vkrt::remove_empty_output_folders();
    if (e.kind == vkrt::DeviceFault::Kind::OutOfMemory) return 6;
    // A timed-out device may still be running: leave at once, without the
    // destructors of static objects.
    if (vkrt::device_work_abandoned()) {
      std::cout.flush();
      std::fflush(nullptr);
      std::_Exit(4);
    }
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "vkrt " << command << ": error: " << e.what() << "\n";
    vkrt::remove_empty_output_folders();  // what it made for outputs it never wrote
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  std::string command = argv[1];
  if (command == "--help" || command == "-h" || (command == "help" && argc == 2)) {
    print_usage(stdout);
    return 0;
  }
  if (command == "--version" || command == "version") return print_version();
  if (command == "help") {
    const Entry* e = find(argv[2]);
    if (!e) {
      print_unknown_command(argv[2]);
      print_usage(stderr);
      return 2;
    }
    return print_help(e->spec());
  }
  const Entry* entry = find(command);
  if (!entry) {
    print_unknown_command(command);
    print_usage(stderr);
    return 2;
  }
  int code = run(*entry, command, argc, argv);
  // With the validation layers on, any message they printed fails the command.
  if (code == 0 && vkrt::validation_messages_in_process() > 0) {
    std::cerr << "vkrt " << command << ": error: " << vkrt::validation_messages_in_process()
              << " Vulkan validation message(s)\n";
    return 3;
  }
  return code;
}
