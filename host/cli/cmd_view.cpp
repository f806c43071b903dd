// vkrt view: the interactive viewer (host/view/viewer.hpp); this file only
// turns the command line into ViewerOptions. Defaults are RenderSettings'
// (shared with vkrt render) unless named here.
#include <cstdio>
#include <string>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/camera_options.hpp"
#include "cli/render_options.hpp"
#include "interactive/view_script.hpp"
#include "io/output_path.hpp"
#include "render/render_settings.hpp"
#include "view/swapchain.hpp"
#include "view/viewer.hpp"
#include "view/window.hpp"
#include "util/nearest_name.hpp"

namespace vkrt::cli {

int run_view(int argc, char** argv, std::chrono::steady_clock::time_point start) {
  Args args(argc, argv, 2, view_command());
  if (args.help()) return print_help(view_command(), args.help_all());
  if (args.positional().size() > 1) throw Error("view takes at most one scene");
  view::ViewerOptions o;
  o.start = start;
  o.scene = args.positional().empty() ? "" : args.positional()[0];
  o.settings = parse_render_settings(args);
  o.width = o.settings.width;
  o.height = o.settings.height;
  if (auto size = args.value("--size")) parse_size(*size, 16384, o.width, o.height);
  o.builder = parse_builder(args.value_or("--builder", builder_name(DEFAULT_BUILDER)));
  o.layout = parse_bvh_layout(args.value_or("--layout", accel_name(DEFAULT_ACCEL)));  // the viewer builds BVHs
  std::string spf = args.value_or("--spp-per-frame", "auto");
  o.spp_per_frame = spf == "auto" ? 0 : args.uint_or("--spp-per-frame", 0, 1, 1024);
  o.target_frame_ms = args.float_or("--frame-ms", 33.0f, 1.0f, 10000.0f);
  o.present_mode = view::parse_present_mode(args.value_or("--present", "fifo"));
  o.frames = args.uint_or("--frames", 0, 1, UINT32_MAX);
  const std::string compile = args.value_or("--compile", o.frames ? "wait" : "background");
  if (compile != "background" && compile != "wait")
    throw Error("--compile: " + unknown_name_message("compile mode", compile, {"background", "wait"}));
  o.wait_for_kernels = compile == "wait";
  o.warmup_frames = args.uint_or("--warmup", 10, 0, UINT32_MAX);
  o.screenshot = args.value_or("--screenshot", "");
  o.json = args.value_or("--json", "");
  o.camera_path = args.value_or("--camera-path", "");
  o.script = args.value_or("--script", "");
  if (!o.script.empty()) o.script_actions = load_view_script(o.script);  // errors before a window opens
  o.tone = ToneMap{parse_tone_curve(args.value_or("--tonemap", tone_curve_name(ToneMap{}.curve))), args.float_or("--exposure", 0.0f, -64.0f, 64.0f)};
  o.overlay = !args.flag("--no-overlay");
  o.quiet = args.flag("--quiet");
  o.context = context_options(args);
  for (const char* flag : {"--camera", "--eye", "--look-at", "--up", "--fov"})
    if (args.value(flag)) {
      o.start_camera = [&args](const Scene& scene, uint32_t w, uint32_t h) {
        CameraChoice c = choose_camera(args, scene, w, h);
        if (!args.flag("--quiet")) std::fprintf(stderr, "vkrt: camera (%s): %s\n", c.source.c_str(), describe_camera(c).c_str());
        return c.camera;
      };
      break;
    }
  if (args.value("--focus-on"))  // the focus of the first scene's start camera, for the window's size
    o.start_focus = [&args](const Scene& scene, const Camera& camera, uint32_t w, uint32_t h) {
      RenderSettings s;
      s.width = w;
      s.height = h;
      apply_focus_on(args, scene, camera, s);
      return s.focus_distance;
    };
  o.load = load_options(args, true);  // --animation chooses what plays, from --time
  o.load.deformation = true;           // a file that animates plays
  o.start_time = o.load.time;
  o.loop = !args.flag("--no-loop");
  o.paused = args.flag("--paused");
  o.animation_step = args.float_or("--animation-step", 0.0f, 0.0f, 1000.0f);
  check_camera_options(args);
  if (!o.screenshot.empty()) check_image_path(o.screenshot);
  if (!o.screenshot.empty() && !is_png_path(o.screenshot)) throw Error("--screenshot writes PNG files");
  if (!o.screenshot.empty()) prepare_output_file(o.screenshot);
  if (!o.json.empty()) prepare_output_file(o.json);
  try {
    view::run_viewer(o);
  } catch (const view::NoDisplayError& e) {
    std::fprintf(stderr, "vkrt view: %s\n", e.what());
    return 5;
  }
  return 0;
}

}  // namespace vkrt::cli
