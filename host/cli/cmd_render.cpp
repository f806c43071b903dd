// vkrt render: supersampled shading with shadows (and AO), PNG or float
// output, optional AOVs, progress on stderr.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/camera_options.hpp"
#include "cli/common.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress_bar.hpp"
#include "cli/render_options.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/device_budget.hpp"
#include "gpu/build_structure.hpp"
#include "gpu/render_pass.hpp"
#include "gpu/render_structure.hpp"
#include "render/gpu_shading.hpp"
#include "scene/load_scene.hpp"
#include "io/output_path.hpp"
#include "render/aov_images.hpp"
#include "render/camera_setup.hpp"
#include "render/tone_map.hpp"
#include "render/view_mode_image.hpp"

namespace vkrt::cli {

namespace {

// Every default is RenderSettings' (render_settings.hpp), shared with vkrt view.
RenderSettings parse_settings(const Args& args) {
  RenderSettings s = parse_render_settings(args);
  if (auto size = args.value("--size")) {
    if (args.value("--width") || args.value("--height"))
      throw Error("--size and --width/--height both set the image size: use one");
    parse_size(*size, 16384, s.width, s.height);
  }
  s.width = args.uint_or("--width", s.width, 1, 16384);
  s.height = args.uint_or("--height", s.height, 1, 16384);
  return s;
}

constexpr const char* DEFAULT_OUTPUT = "out/render.png";

}  // namespace

Command render_command() {
  const RenderSettings d;
  return {"render", "[SCENE] [options]",
          "Render a scene to an image file.",
          "SCENE: .gltf/.glb, .obj, .ply, a procedural: spec, or the built-in Cornell box when absent. Progress and log lines\n"
          "go to stderr, one summary line per image to stdout.",
          std::vector<Option>{
              {"-o", "FILE", "the image: .png (8-bit sRGB, tone-mapped), .exr or .pfm (linear float); folders are made",
               DEFAULT_OUTPUT},
              {"--size", "WxH", "image size, pixels, 1 to 16384 each (W alone: square)",
               std::to_string(d.width) + "x" + std::to_string(d.height)},
              {"--width", "W", "image width, pixels, 1 to 16384 (--size's W)", std::to_string(d.width)},
              {"--height", "H", "image height, pixels, 1 to 16384 (--size's H)", std::to_string(d.height)},
              {"--aov", "LIST", "also write these float images (comma-separated): depth, normal, primid, heat, albedo; each "
               "beside FILE as STEM.NAME.exr (.pfm for a .pfm FILE), and as layers of FILE when it is .exr", "none"},
              {"--tonemap", "CURVE", "PNG tone curve: aces (filmic: highlights roll off), reinhard, clamp (exact below 1)",
               tone_curve_name(ToneMap{}.curve)},
              {"--exposure", "STOPS", "PNG exposure, stops, -64 to 64", "0"},
              {"--json", "FILE", "write the render's figures as JSON (docs/formats.md; an array for --turntable)",
               "none"},
              {"--time-limit", "SECONDS",
               "stop each image (each frame of --turntable or --frames) after the sample pass that crosses this "
               "much render time (after the kernels are compiled) and write it with the samples it has (exit 0; the "
               "JSON says stopped: time-limit)",
               "none"},
              {"--turntable", "N", "render N frames turning the camera about the vertical through its look-at point, "
               "to STEM-0000.EXT, STEM-0001.EXT, ...; 1 to 100000", "1"},
              {"--frames", "A:B", "render the scene's animation (--animation) from frame A to frame B, both included, "
               "frame f posed at f / FPS seconds, each to -o with its number: a printf pattern such as "
               "out/frame_%04d.png, else STEM-NNNN.EXT; one progress bar over the sequence, a line per frame; "
               "processes given disjoint ranges write one sequence (docs/user-guide.md)", "none"},
              {"--fps", "F", "--frames: frames per second, 0.001 to 10000", "24"}} +
              camera_option_group() + quiet_option() + render_option_group() + load_option_group() +
                  device_option_group() +
                  advanced({{"--builder", "B", "BVH builder: " + spaced_list(all_builder_names()),
                             builder_name(DEFAULT_BUILDER)},
                            {"--layout", "L", "node layout: " + spaced_list(bvh_layout_names()) +
                             " (binary, or 4-/8-wide with quantised boxes; the same image; --structure bvh only)",
                             accel_name(DEFAULT_ACCEL)},
                            {"--profile", "", "time every stage of the renderer and print each one's share of the GPU time",
                             ""}}) +
                  advanced(structure_option_group()) + advanced(intersect_option_group()),
          ""};
}

namespace {

// OUTPUT itself, or for frame i of a turntable STEM-iiii.EXT (4 digits, more
// when there are more frames).
std::string frame_path(const std::string& output, uint32_t frame, uint32_t frames) {
  if (frames <= 1) return output;
  size_t slash = output.find_last_of('/');
  size_t dot = output.rfind('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) dot = output.size();
  int digits = std::max(4, int(std::to_string(frames - 1).size()));
  char number[32];
  std::snprintf(number, sizeof number, "-%0*u", digits, frame);
  return output.substr(0, dot) + number + output.substr(dot);
}

// Frame f of a sequence: OUTPUT as a printf pattern of f (one conversion
// of an integer, %d or %0Nd, %% for a %), else STEM-NNNN.EXT with at
// least 4 digits. The name depends on f alone, so processes rendering
// different ranges name the frames alike.
std::string sequence_path(const std::string& output, uint32_t frame) {
  std::string out;
  bool converted = false;
  for (size_t i = 0; i < output.size(); ++i) {
    if (output[i] != '%') {
      out += output[i];
      continue;
    }
    if (i + 1 < output.size() && output[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    size_t k = i + 1;
    const bool zero = k < output.size() && output[k] == '0';
    if (zero) ++k;
    size_t width_start = k;
    while (k < output.size() && std::isdigit(static_cast<unsigned char>(output[k]))) ++k;
    if (k >= output.size() || output[k] != 'd' || converted || k - width_start > 2)
      throw Error("-o '" + output + "': a sequence's pattern takes one %d or %0Nd (N up to 99), and %% for a %");
    const int width = width_start < k ? std::stoi(output.substr(width_start, k - width_start)) : 0;
    char number[128];
    std::snprintf(number, sizeof number, zero ? "%0*u" : "%*u", width, frame);
    out += number;
    converted = true;
    i = k;
  }
  if (converted) return out;
  char number[32];
  std::snprintf(number, sizeof number, "-%04u", frame);
  size_t slash = output.find_last_of('/'), dot = output.rfind('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) dot = output.size();
  return output.substr(0, dot) + number + output.substr(dot);
}

nlohmann::json camera_json(const CameraChoice& c) {
  auto v = [](glm::vec3 x) { return nlohmann::json::array({x.x, x.y, x.z}); };
  return {{"eye", v(c.camera.position)},
          {"look_at", v(c.look_at)},
          {"up", v(c.up)},
          {"forward", v(c.camera.forward)},
          {"fov_degrees", double(c.camera.yfov) * 180.0 / 3.14159265358979323846},
          {"source", c.source}};
}

}  // namespace

namespace {

// What run_render reads from its options, checked before any work.
struct RenderJob {
  std::string scene_path, output;
  RenderSettings settings;
  std::vector<Aov> aovs;
  ToneMap tone;
  uint32_t frames = 1;          // a turntable's, or a sequence's (last - first + 1)
  // --frames A:B: an animation sequence, frame f posed at f / fps seconds.
  bool sequence = false;
  uint32_t first_frame = 0;
  double fps = 24.0;
  bool png = false;
  BuilderKind builder = DEFAULT_BUILDER;
  Accel accel = DEFAULT_ACCEL;
  IntersectTests tests;
  StructureOptions structure_options;
  bool profile = false;
  double time_limit_s = 0;  // --time-limit: 0 for none
};

RenderJob parse_job(const Args& args) {
  RenderJob j;
  if (args.positional().size() > 1) throw Error("render takes at most one scene");
  j.scene_path = args.positional().empty() ? "" : args.positional()[0];
  j.output = args.value_or("-o", DEFAULT_OUTPUT);
  j.settings = parse_settings(args);
  j.aovs = parse_aovs(args.value_or("--aov", ""));
  j.settings.aovs = !j.aovs.empty();
  j.tone = {parse_tone_curve(args.value_or("--tonemap", tone_curve_name(ToneMap{}.curve))), args.float_or("--exposure", 0.0f, -64.0f, 64.0f)};
  j.frames = args.uint_or("--turntable", 1, 1, 100000);
  if (auto range = args.value("--frames")) {
    if (args.value("--turntable")) throw Error("--frames and --turntable both make frames: give one");
    if (args.value("--time")) throw Error("--frames poses each frame at its own time: leave out --time");
    const FrameRange r = parse_frame_range(*range);
    j.sequence = true;
    j.first_frame = r.first;
    j.frames = r.last - r.first + 1;
    j.fps = args.float_or("--fps", 24.0f, 0.001f, 10000.0f);
  } else if (args.value("--fps")) {
    throw Error("--fps applies to --frames");
  }
  check_image_path(j.output);
  // A PNG is the display pass's 8-bit output, as the viewer shows it; an
  // inspection view's, its colour mapping (render/view_mode_image.hpp).
  j.png = is_png_path(j.output);
  j.builder = parse_builder(args.value_or("--builder", builder_name(DEFAULT_BUILDER)));
  j.tests = intersect_tests(args);
  j.accel = accel_of(args);
  j.structure_options = structure_options(args);
  j.profile = args.flag("--profile");
  j.time_limit_s = args.float_or("--time-limit", 0.0f, 0.001f, 1e7f);
  if (!is_bvh(j.accel) && (args.value("--tri-test") || args.value("--box-test")))
    throw Error("--tri-test and --box-test apply to --structure bvh only (the other structures trace with the exact tests)");
  check_camera_options(args);
  // Every output file is checked (its folder made) before any work.
  for (uint32_t f = 0; f < j.frames; f += std::max(1u, j.frames - 1)) {  // the first and the last frame's names
    const std::string path = j.sequence ? sequence_path(j.output, j.first_frame + f) : frame_path(j.output, f, j.frames);
    prepare_output_file(path);
    for (Aov aov : j.aovs) prepare_output_file(aov_output_path(path, aov));
  }
  if (auto json_path = args.value("--json")) prepare_output_file(*json_path);
  return j;
}

// Builds the job's structure (any kind, one path) and says what it built.
RenderStructure build_logged(Context& context, const Scene& scene, const RenderJob& j) {
  RenderStructure structure = build_render_structure(context, scene, j.accel, j.builder, j.structure_options);
  if (structure.two) {
    say("%s", describe_two_levels(*structure.two, j.builder, j.accel).c_str());
    return structure;
  }
  const BuiltStructure& built = structure.one;
  if (built.bvh) {
    const BuiltBvh& b = *built.bvh;
    say("built %s BVH on %s: %u nodes in %.1f ms", builder_name(j.builder).c_str(), context.info().name.c_str(),
        b.gpu.node_count, b.host_ms);
    if (j.accel != Accel::Bvh2)
      say("encoded it as %s on the %s: %u nodes, %.1f MiB, in %.1f ms", accel_name(j.accel).c_str(),
          b.encoder == "gpu" ? "device" : "host", b.gpu.node_count, double(layout_bytes(b.gpu)) / (1 << 20), b.encode_ms);
  } else {
    say("built the %s on the %s: %llu cells or nodes, %.2f references per triangle, %.1f MiB, in %.1f ms",
        accel_name(j.accel).c_str(), built.stats.built_on == "gpu" ? "device" : "host",
        (unsigned long long)built.stats.nodes, built.stats.refs_per_triangle(scene.triangle_count()),
        double(built.stats.bytes) / (1 << 20), built.stats.build_ms);
  }
  return structure;
}

// The shares of the stages' GPU time (--profile), largest first.
std::string stage_shares(const RenderOutput& out) {
  double total = 0;
  for (const auto& [name, ms] : out.stage_ms) total += ms;
  std::vector<std::pair<double, std::string>> order;
  for (const auto& [name, ms] : out.stage_ms) order.push_back({ms, name});
  std::sort(order.rbegin(), order.rend());
  std::string text;
  char part[96];
  for (const auto& [ms, name] : order) {
    std::snprintf(part, sizeof part, "%s%s %.1f%% (%.1f ms)", text.empty() ? "" : ", ", name.c_str(),
                  total > 0 ? 100.0 * ms / total : 0.0, ms);
    text += part;
  }
  return text;
}

nlohmann::json frame_record(const RenderJob& j, const Scene& scene, const Context& context, const std::string& path,
                            const CameraChoice& camera, const RenderOutput& out, double render_ms, double build_ms,
                            double compile_ms, uint64_t queue_bytes, const std::string& stopped_by) {
  const RenderSettings& settings = j.settings;
  // Mrays/s: rays traced (as the shader counts them) per second of GPU
  // time, or of wall time without timestamps; the progress line's figure.
  const double rays = double(out.rays());
  nlohmann::json r = {{"scene", scene.source},
                      {"output", path},
                      {"device", context.info().name},
                      {"triangles", drawn_triangles(scene)},
                      {"levels", renders_two_levels(scene, j.accel) ? 2 : 1},
                      {"builder", builder_name(j.builder)},
                      {"structure", is_bvh(j.accel) ? "bvh" : accel_name(j.accel)},
                      {"layout", is_bvh(j.accel) ? accel_name(j.accel) : "-"},
                      {"tri_test", triangle_test_name(j.tests.triangle)},
                      {"box_test", box_test_name(j.tests.box)},
                      {"width", settings.width},
                      {"height", settings.height},
                      {"spp", settings.spp},
                      {"samples_done", out.samples_done},
                      {"spp_min", out.spp_min},
                      {"spp_max", out.spp_max},
                      {"interrupted", out.interrupted},
                      {"stopped", stopped_by},
                      {"sampler", sampler_name(settings.sampler)},
                      {"filter", filter_name(settings.filter)},
                      {"seed", settings.seed},
                      {"ao", settings.ao_samples},
                      {"shadows", settings.shadows},
                      {"camera", camera_json(camera)},
                      {"render_ms", render_ms},
                      {"gpu_ms", out.gpu_ms},
                      {"compile_ms", compile_ms},
                      {"dispatches", out.dispatches},
                      {"waves", out.waves},
                      {"primary_rays", out.primary_rays()},
                      {"shadow_rays", out.shadow_rays()},
                      {"ao_rays", out.ao_rays()},
                      {"bounce_rays", out.bounce_rays()},
                      {"integrator", integrator_name(settings.integrator)},
                      {"mrays", out.gpu_ms > 0 ? rays / (out.gpu_ms * 1e3) : rays / (render_ms * 1e3)},
                      {"nodes_per_ray", rays > 0 ? double(out.nodes_visited()) / rays : 0.0},
                      {"tris_per_ray", rays > 0 ? double(out.tris_tested()) / rays : 0.0},
                      {"build_ms", build_ms},
                      {"queue_bytes", queue_bytes}};
  if (!out.stage_ms.empty()) r["stage_ms"] = out.stage_ms;
  return r;
}

void write_outputs(const RenderJob& j, const std::string& path, const RenderOutput& out) {
  if (j.png) write_png_rgba8(path, out.image.width, out.image.height, out.display);
  else if (!j.aovs.empty() && is_exr_path(path)) write_layered_exr(path, out, j.aovs);
  else write_image(path, out.image);
  for (Aov aov : j.aovs) {
    std::string aov_path = aov_output_path(path, aov);
    write_aov_image(aov_path, aov_image(out, aov));
    say("wrote %s", aov_path.c_str());
  }
}

void print_summary(const RenderJob& j, const std::string& path, const RenderOutput& out, const nlohmann::json& r,
                   double total_ms) {
  const RenderSettings& settings = j.settings;
  const std::string spp_text = !out.interrupted ? std::to_string(settings.spp) + " spp"
                               : (out.spp_min == out.spp_max ? std::to_string(out.spp_min)
                                                             : std::to_string(out.spp_min) + "-" +
                                                                   std::to_string(out.spp_max)) +
                                     " of " + std::to_string(settings.spp) + " spp (stopped)";
  std::printf("%s: %ux%u, %s (%s, %s filter), %.0f ms render (%.1f ms GPU, %llu waves), "
              "%.2f Mrays/s (%.2f M primary, %.2f M bounce, %.2f M shadow, %.2f M AO rays), %.1f nodes and %.1f "
              "triangles per ray, total %.1f ms\n",
              path.c_str(), settings.width, settings.height, spp_text.c_str(), sampler_name(settings.sampler).c_str(),
              filter_name(settings.filter).c_str(), r["render_ms"].get<double>(), out.gpu_ms,
              (unsigned long long)out.waves, r["mrays"].get<double>(), out.primary_rays() / 1e6,
              out.bounce_rays() / 1e6, out.shadow_rays() / 1e6, out.ao_rays() / 1e6, r["nodes_per_ray"].get<double>(),
              r["tris_per_ray"].get<double>(), total_ms);
  std::fflush(stdout);  // before the next frame's log lines on stderr, also when stdout is a pipe
}

}  // namespace

int run_render(int argc, char** argv) {
  Args args(argc, argv, 2, render_command());
  if (args.help()) return print_help(render_command(), args.help_all());
  InterruptGuard interrupt;  // SIGINT/SIGTERM: the image so far is written, exit 128 + signal
  apply_quiet(args);
  RenderJob job = parse_job(args);
  const RenderSettings& settings = job.settings;

  Stopwatch total;
  auto frame_time = [&](uint32_t k) { return double(job.first_frame + k) / job.fps; };
  // The BVH structures render an instanced scene in two levels (the
  // --instances rule), the cell structures the flattened scene.
  const bool bvh = is_bvh(job.accel);
  if (!bvh && args.value_or("--instances", "auto") == "two-level")
    throw Error("--instances two-level: --structure " + accel_name(job.accel) +
                " renders the flattened scene (two levels are for the BVH structures)");
  Scene scene = load_scene_logged(job.scene_path, args, bvh,
                                  job.sequence ? std::optional<double>(frame_time(0)) : std::nullopt);
  if (!bvh && scene.mesh_instances > 1)
    say("note: --structure %s renders the flattened scene (two levels are for the BVH structures)",
        accel_name(job.accel).c_str());
  if (settings.view_mode == gpu::VIEW_BVH_DEPTH && renders_two_levels(scene, job.accel))
    throw Error("--view bvh-depth: the two-level trace tracks no BVH depth; give --instances flatten for this "
                "scene's one-level tree");
  // A sequence's camera and focus are the same in every process, whichever
  // range it renders: chosen on the pose at time 0 (automatic framing frames
  // that pose, --focus-on traces it), but a file's camera, which the
  // animation may move, is taken from each frame's own pose.
  // A sequence's later poses load silently (the first frame's load line
  // speaks for them).
  auto posed_at = [&](double t) {
    GltfLoadOptions options = load_options(args, true);
    if (!bvh) options.instances = InstancesMode::Flatten;
    options.time = t;
    return load_scene(job.scene_path, options);
  };
  std::optional<Scene> at_zero;
  if (job.sequence && job.first_frame != 0) at_zero = posed_at(0.0);
  const Scene& pose_zero = at_zero ? *at_zero : scene;
  CameraChoice start = choose_camera(args, pose_zero, settings.width, settings.height);
  const bool file_camera = start.source.rfind("file camera", 0) == 0;
  apply_focus_on(args, pose_zero, start.camera, job.settings);
  if (file_camera && at_zero) start = choose_camera(args, scene, settings.width, settings.height);
  Context context(context_options(args));
  check_render_fits(context, scene.source, settings.width, settings.height, settings.aovs, scene,
                    renders_two_levels(scene, job.accel));  // before GPU work
  // Two levels or one, per pose: a frame whose pose keeps no instances (an
  // instance scaled to 0 is flattened: instance_problem) renders flattened.
  GpuShading shading = upload_shading(context, scene, settings, renders_two_levels(scene, job.accel));
  RenderPass pass(context, job.tests, settings.paths_in_flight);
  // The render's kernels compile in the background while the structure is
  // built; the first run on a machine says so (a cold compile takes seconds).
  const gpu::RenderParams first = make_render_params(start.camera, settings, world_bounds(scene), 0, shading.lighting);
  pass.ready(job.accel, shading.features, first);
  const std::vector<std::string> compiling = pass.uncached_kernels(job.accel, shading.features, first);
  if (!compiling.empty()) {
    std::string names;
    for (const std::string& n : compiling) names += (names.empty() ? "" : ", ") + n;
    say("compiling %zu kernel%s for this scene (%s): the first run on this machine compiles them, later runs load "
        "them from the shader cache",
        compiling.size(), compiling.size() == 1 ? "" : "s", names.c_str());
  }
  RenderStructure built = build_logged(context, scene, job);
  say("%s", shading.lighting.summary.c_str());
  if (!job.tests.exact())
    say("traversal tests: %s triangles, %s boxes (not the exact ones: rays may leak)",
        triangle_test_name(job.tests.triangle).c_str(), box_test_name(job.tests.box).c_str());
  pass.set_stage_timing(job.profile);
  gpu::DisplayPush display = tone_map_push(job.tone);
  nlohmann::json records = nlohmann::json::array();
  // A sequence's progress: one bar over every frame's samples, its time
  // from the sequence's start (the frames' loads and builds included).
  ProgressBar sequence_bar(settings.spp, job.sequence && !quiet());
  Stopwatch sequence_time;
  RenderProgress sequence_done;  // the frames finished so far
  for (uint32_t frame = 0; frame < job.frames; ++frame) {
    if (job.sequence && frame > 0) {  // the next pose: loaded, shaded and built again
      scene = posed_at(frame_time(frame));
      shading = upload_shading(context, scene, settings, renders_two_levels(scene, job.accel));
      built = build_render_structure(context, scene, job.accel, job.builder, job.structure_options);
    }
    const GpuAccel& traced = built.device();
    const std::string path =
        job.sequence ? sequence_path(job.output, job.first_frame + frame) : frame_path(job.output, frame, job.frames);
    const CameraChoice camera = !job.sequence ? turntable_frame(start, frame, job.frames)
                                : file_camera && frame > 0 ? choose_camera(args, scene, settings.width, settings.height)
                                                           : start;
    if (!job.sequence || frame == 0) say("camera (%s): %s", camera.source.c_str(), describe_camera(camera).c_str());
    if (job.frames > 1 && !job.sequence) say("frame %u of %u: %s", frame + 1, job.frames, path.c_str());
    gpu::RenderParams params =
        make_render_params(camera.camera, settings, world_bounds(scene), traced.node_count, shading.lighting);
    // The kernels first, compiled in parallel, their time apart from the
    // render's (GPU time, Mrays/s and the ETA start after them).
    Stopwatch compile_time;
    pass.prepare(traced, shading, params, [&](const std::string& label, double ms) {
      if (!compiling.empty() && ms >= 50.0) say("kernel %s compiled in %.1f s", label.c_str(), ms / 1e3);
    });
    const double compile_ms = compile_time.ms();
    if (!compiling.empty() && frame == 0)
      say("kernels ready after %.1f s more of compiling (not counted in the render's time, Mrays/s or ETA)",
          compile_ms / 1e3);
    ProgressBar bar(settings.spp, !quiet() && !job.sequence);
    Stopwatch render_time;
    // A signal or the time limit stops the render after the pass in flight.
    std::atomic<bool> stop = false;
    bool over_time = false;
    RenderOutput out = pass.render(
        traced, shading, params, settings.paths_in_flight,
        [&](const RenderProgress& p) {
          bar.update(p);
          if (job.sequence) {
            RenderProgress all = p;
            all.samples_total = p.samples_total * job.frames;
            all.samples_done = sequence_done.samples_done + p.samples_done;
            all.elapsed_ms = sequence_time.ms();
            all.gpu_ms = sequence_done.gpu_ms + p.gpu_ms;
            all.rays_done = sequence_done.rays_done + p.rays_done;
            sequence_bar.update(all);
          }
          over_time = over_time || (job.time_limit_s > 0 && p.elapsed_ms >= job.time_limit_s * 1e3);
          if (interrupt.flag().load() || over_time) stop = true;
        },
        job.png && settings.view_mode == gpu::VIEW_SHADED ? &display : nullptr, &stop);
    if (job.png && settings.view_mode != gpu::VIEW_SHADED) {
      const float range = view_mode_range(out.image, settings.view_mode);
      out.display = view_mode_rgba8(out.image, settings.view_mode, range, settings.light.background);
      if (display_mode(settings.view_mode) != gpu::DISPLAY_COLOUR)
        say("--view %s: the colour scale runs from 0 to %.6g (the image's largest value)",
            view_mode_name(settings.view_mode).c_str(), double(range));
    }
    bar.finish();
    if (job.sequence) {
      sequence_done.samples_done += uint64_t(settings.width) * settings.height * settings.spp;
      sequence_done.gpu_ms += out.gpu_ms;
      sequence_done.rays_done += out.rays();
      sequence_bar.finish();  // the frame's line below, then the bar again
    }
    const std::string stopped_by = !out.interrupted           ? ""
                                   : interrupt.signal() != 0 ? interrupt.signal_name()
                                                             : "time-limit";
    if (out.interrupted)
      std::printf("%s: %s %s after %.1f s, %llu waves: the image holds %u to %u of %u samples per pixel\n", path.c_str(),
                  stopped_by == "time-limit" ? "stopped by" : "interrupted by",
                  stopped_by == "time-limit" ? "--time-limit" : stopped_by.c_str(), render_time.ms() / 1e3,
                  (unsigned long long)out.waves, out.spp_min, out.spp_max, settings.spp);
    const double render_ms = render_time.ms();
    if (out.stats.stack_overflows)
      throw Error(std::to_string(out.stats.stack_overflows) + " rays overflowed the traversal stack");
    write_outputs(job, path, out);
    if (job.profile) say("stages (GPU time): %s", stage_shares(out).c_str());
    records.push_back(frame_record(job, scene, context, path, camera, out, render_ms, built.build_ms(), compile_ms,
                                   pass.state_bytes(), stopped_by));
    if (job.sequence) {
      records.back()["frame"] = job.first_frame + frame;
      records.back()["time"] = frame_time(frame);
    }
    print_summary(job, path, out, records.back(), total.ms());
    if (interrupt.signal() != 0) break;  // no further frames after a signal
  }
  if (auto json_path = args.value("--json")) {
    // One render: its object; a turntable: an array of one object per frame.
    write_text_file(*json_path, (records.size() == 1 && job.frames == 1 ? records[0] : records).dump(2) + "\n");
  }
  return interrupt.signal() != 0 ? 128 + interrupt.signal() : 0;
}

}  // namespace vkrt::cli
