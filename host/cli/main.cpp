// vkrt: GPU compute ray tracer on Vulkan. `vkrt help` lists the commands.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "vk/instance.hpp"

namespace {

constexpr const char* USAGE = R"(usage: vkrt COMMAND [options]
commands:
  info [--device NAME|INDEX]                      list Vulkan devices and the features vkrt uses
  render [SCENE] [-o FILE.png|.exr|.pfm] [--width W] [--height H] [--spp N] [--sampler S]
         [--filter F] [--seed N] [--ao N] [--ao-distance D] [--no-shadows] [--aov LIST]
         [--tonemap clamp|reinhard] [--exposure STOPS] [--builder B] [--json FILE] [--quiet]
                                                  render SCENE (default: the built-in Cornell box);
                                                  samplers random, stratified, r2, sobol (default);
                                                  filters box, tent, gaussian (default);
                                                  AOVs depth, normal, primid, heat (float files)
  trace SCENE --rays FILE --hits FILE [--builder B] [--any-hit] [--device D]
                                                  trace binary rays, write binary hits (docs/formats.md)
  export-triangles SCENE FILE                     write the scene's triangles (docs/formats.md)
  build-stats SCENE... [--builder LIST] [--reps N] [--json FILE]
                                                  build times per pass, nodes, depth, memory, SAH cost
  bench-sort [--n N,N...] [--reps R]              GPU radix sort against std::stable_sort, same pairs
  compare A B [--json FILE]                       RMSE, PSNR and mean FLIP of image B against reference A
                                                  (.png, .exr, .pfm; no GPU)
  bench SCENE... [--builders LIST] [--rays primary,shadow,diffuse] [--reps N] [--size W[xH]] [--json FILE]
                                                  every builder, Embree and the driver's acceleration
                                                  structures on the same rays: build, trace, agreement
  view [SCENE] [--size WxH] [--builder B] [--sampler S] [--filter F] [--spp TARGET] [--spp-per-frame N|auto]
       [--frame-ms MS] [--present fifo|mailbox|immediate] [--view MODE] [--no-overlay] [--frames N]
       [--warmup N] [--screenshot FILE.png] [--json FILE] [--camera-path FILE|orbit] [--script FILE]
                                                  interactive window (GLFW, X11/Wayland): progressive
                                                  refinement, overlay, live builder switch (docs/viewer.md);
                                                  exit 5 when there is no display
common options: --device NAME|INDEX, --validation (Vulkan validation layers),
                --allow-external-paths (glTF URIs may leave the scene's folder)
builders: lbvh (default), lbvh63, sah-sweep (or sah), sah-binned, median-object, median-spatial
)";

const auto g_process_start = std::chrono::steady_clock::now();

int run(const std::string& command, int argc, char** argv) {
  try {
    if (command == "info") return vkrt::cli::run_info(argc, argv);
    if (command == "render") return vkrt::cli::run_render(argc, argv);
    if (command == "trace") return vkrt::cli::run_trace(argc, argv);
    if (command == "export-triangles") return vkrt::cli::run_export_triangles(argc, argv);
    if (command == "build-stats") return vkrt::cli::run_build_stats(argc, argv);
    if (command == "bench-sort") return vkrt::cli::run_bench_sort(argc, argv);
    if (command == "compare") return vkrt::cli::run_compare(argc, argv);
    if (command == "bench") return vkrt::cli::run_bench(argc, argv);
    if (command == "view") return vkrt::cli::run_view(argc, argv, g_process_start);
    std::cerr << "vkrt: unknown command '" << command << "'\n" << USAGE;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vkrt " << command << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::cout << USAGE;
    return argc < 2 ? 2 : 0;
  }
  std::string command = argv[1];
  int code = run(command, argc, argv);
  // With the validation layers on, any message they printed fails the command.
  if (code == 0 && vkrt::validation_messages_in_process() > 0) {
    std::cerr << "vkrt " << command << ": error: " << vkrt::validation_messages_in_process()
              << " Vulkan validation message(s)\n";
    return 3;
  }
  return code;
}
