// What `vkrt view` accepts (its --help), and the list of every command;
// here, not in cmd_view.cpp, so that the library without the window
// (vkrt_cli) has every command's options.
#include <string>

#include "cli/commands.hpp"
#include "cli/camera_options.hpp"
#include "gpu/build_bvh.hpp"
#include "render/render_settings.hpp"
#include "render/tone_map.hpp"

namespace vkrt::cli {

Command view_command() {
  const RenderSettings d;
  return {"view", "[SCENE] [options]",
          "Open an interactive window on a scene.",
          "It shows SCENE (.gltf/.glb, .obj, .ply, a procedural: spec, or the Cornell box) refining while nothing\n"
          "changes (docs/viewer.md). The render options are vkrt render's; --spp is the number of samples to\n"
          "accumulate, then stop.",
          std::vector<Option>{
              {"--size", "WxH", "window size, pixels, 1 to 16384 each; the render follows it",
               std::to_string(d.width) + "x" + std::to_string(d.height)},
              {"--builder", "B", "BVH builder (switch live in the overlay): " + spaced_list(all_builder_names()),
               builder_name(DEFAULT_BUILDER)},
              {"--layout", "L", "node layout: " + spaced_list(bvh_layout_names()) + " (the same image)",
               accel_name(DEFAULT_ACCEL)},
              {"--spp-per-frame", "N|auto", "samples of every pixel per still frame (1 to 1024), or as the budget allows",
               "auto"},
              {"--frame-ms", "MS", "frame-time budget of auto and of the moving preview, milliseconds, 1 to 10000",
               "33"},
              {"--tonemap", "CURVE", "display tone curve: aces (filmic), reinhard, clamp", tone_curve_name(ToneMap{}.curve)},
              {"--exposure", "STOPS", "display exposure, stops, -64 to 64", "0"},
              {"--no-overlay", "", "start with the overlay hidden (H toggles it)", ""},
              {"--no-loop", "", "an animation stops at its end (by default it starts again)", ""},
              {"--paused", "", "an animation starts paused (space plays it)", ""}} +
              camera_option_group() + quiet_option() + render_option_group() + load_option_group() + device_option_group() +
              advanced({{"--present", "MODE", "swapchain present mode: fifo, mailbox, immediate", "fifo"},
                        {"--frames", "N", "scripted runs: render N frames, then exit", "until the window closes"},
              {"--compile", "MODE", "a kernel not compiled yet: background (the window keeps showing the last image, "
               "or the fast kernels' without textures, while it compiles) or wait (the frame that needs it waits)",
               "background; wait with --frames"},
              {"--warmup", "N", "scripted runs: frames left out of the --json summary", "10"},
              {"--screenshot", "FILE.png", "scripted runs: write the last shown image after the last frame", "none"},
              {"--json", "FILE", "scripted runs: per-frame times, rays, samples and their summary", "none"},
              {"--camera-path", "orbit|FILE", "move the camera every frame: a turn around the pivot, or JSON keys",
               "none"},
              {"--script", "FILE", "actions at given frames (resize, builder, load, ...; docs/viewer.md)", "none"},
              {"--animation-step", "S", "an animation advances S seconds per frame, not by the clock (recordings, "
               "benchmarks), 0 to 1000", "0: the clock"}}),
          "keys: drag orbit, shift/middle drag pan, wheel zoom, right drag look, WASD/QE fly (shift faster),\n"
          "      F frame, R reset camera, P screenshot, H overlay, space play/pause an animation, Esc quit;\n"
          "      drop a file to load it; an animated glTF file plays --animation (default the first; all: every\n"
          "      one) from --time (default its first key)\n"
          "exit codes: 0 ok, 1 error, 3 validation messages, 5 no display"};
}

std::vector<Command> all_commands() {
  return {info_command(),       render_command(),      view_command(),    compare_command(),   trace_command(),
          rays_command(),        export_triangles_command(), build_stats_command(), bench_command(),
          bench_sort_command()};
}

}  // namespace vkrt::cli
