// vkrt render: supersampled shading with shadows (and AO), PNG or float
// output, optional AOVs, progress on stderr.
#include <optional>
#include <algorithm>
#include <cmath>
#include <cstdio>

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
#include "io/output_path.hpp"
#include "render/aov_images.hpp"
#include "render/camera_setup.hpp"
#include "render/tone_map.hpp"

namespace vkrt::cli {

namespace {

// Every default is RenderSettings' (render_settings.hpp), shared with vkrt view.
RenderSettings parse_settings(const Args& args) {
  RenderSettings s = parse_render_settings(args);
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
              {"--width", "W", "image width, pixels, 1 to 16384", std::to_string(d.width)},
              {"--height", "H", "image height, pixels, 1 to 16384", std::to_string(d.height)},
              {"--builder", "B", "BVH builder: " + spaced_list(all_builder_names()), builder_name(DEFAULT_BUILDER)},
              {"--layout", "L", "node layout: " + spaced_list(all_layout_names()) +
               " (binary, or 4-/8-wide with quantised boxes; the same image; --structure bvh only)",
               layout_name(DEFAULT_LAYOUT)},
              {"--aov", "LIST", "also write these float images (comma-separated): depth, normal, primid, heat, albedo; each "
               "beside FILE as STEM.NAME.exr (.pfm for a .pfm FILE), and as layers of FILE when it is .exr", "none"},
              {"--tonemap", "CURVE", "PNG tone curve: clamp, reinhard", "clamp"},
              {"--exposure", "STOPS", "PNG exposure, stops, -64 to 64", "0"},
              {"--json", "FILE", "write the render's figures as JSON (docs/formats.md; an array for --turntable)",
               "none"},
              {"--turntable", "N", "render N frames turning the camera about the vertical through its look-at point, "
               "to STEM-0000.EXT, STEM-0001.EXT, ...; 1 to 100000", "1"}} +
              camera_option_group() + structure_option_group() + quiet_option() + render_option_group() +
                  intersect_option_group() + load_option_group() + device_option_group(),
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

int run_render(int argc, char** argv) {
  Args args(argc, argv, 2, render_command());
  if (args.help()) return print_help(render_command());
  InterruptGuard interrupt;  // SIGINT/SIGTERM: the image so far is written, exit 128 + signal
  apply_quiet(args);
  if (args.positional().size() > 1) throw Error("render takes at most one scene");
  std::string scene_path = args.positional().empty() ? "" : args.positional()[0];
  std::string output = args.value_or("-o", DEFAULT_OUTPUT);
  RenderSettings settings = parse_settings(args);
  std::vector<Aov> aovs = parse_aovs(args.value_or("--aov", ""));
  settings.aovs = !aovs.empty();
  ToneMap tone{parse_tone_curve(args.value_or("--tonemap", "clamp")), args.float_or("--exposure", 0.0f, -64.0f, 64.0f)};
  const uint32_t frames = args.uint_or("--turntable", 1, 1, 100000);
  check_image_path(output);
  // A PNG is the display pass's 8-bit output, as the viewer shows it.
  const bool png = is_png_path(output);
  if (png && settings.view_mode != gpu::VIEW_SHADED)
    throw Error("--view " + view_mode_name(settings.view_mode) + " is for vkrt view and float outputs (.exr, .pfm)");
  BuilderKind builder = parse_builder(args.value_or("--builder", builder_name(DEFAULT_BUILDER)));
  const BvhLayout layout = parse_layout(args.value_or("--layout", layout_name(DEFAULT_LAYOUT)));
  const IntersectTests tests = intersect_tests(args);
  const StructureKind structure = structure_of(args);
  const StructureOptions structure_opts = structure_options(args);
  if (structure != StructureKind::Bvh && args.value("--layout")) throw Error("--layout applies to --structure bvh only");
  if (structure != StructureKind::Bvh && (args.value("--tri-test") || args.value("--box-test")))
    throw Error("--tri-test and --box-test apply to --structure bvh only (the other structures trace with the exact tests)");
  check_camera_options(args);
  // Every output file is checked (its folder made) before any work.
  for (uint32_t f = 0; f < frames; f += std::max(1u, frames - 1)) {  // the first and the last frame's names
    prepare_output_file(frame_path(output, f, frames));
    for (Aov aov : aovs) prepare_output_file(aov_output_path(frame_path(output, f, frames), aov));
  }
  if (auto json_path = args.value("--json")) prepare_output_file(*json_path);

  Stopwatch total;
  Scene scene = load_scene_logged(scene_path, args);
  const CameraChoice start = choose_camera(args, scene, settings.width, settings.height);
  Context context(context_options(args));
  check_render_fits(context, scene.source, settings.width, settings.height, settings.aovs, scene);  // before GPU work
  std::optional<BuiltBvh> bvh;
  std::optional<BuiltStructure> other;
  double build_ms = 0;
  if (structure == StructureKind::Bvh) {
    bvh.emplace(build_bvh(context, scene, builder));
    say("built %s BVH on %s: %u nodes in %.1f ms", builder_name(builder).c_str(), context.info().name.c_str(),
        bvh->gpu.node_count, bvh->host_ms);
    if (layout != BvhLayout::Bvh2) {
      encode_layout(context, scene, *bvh, layout);
      say("encoded it as %s on the %s: %u nodes, %.1f MiB, in %.1f ms", layout_name(layout).c_str(),
          bvh->encoder == "gpu" ? "device" : "host", bvh->gpu.node_count, double(layout_bytes(bvh->gpu)) / (1 << 20),
          bvh->encode_ms);
    }
    build_ms = bvh->host_ms;
  } else {
    other.emplace(build_structure(context, scene, structure, builder, structure_opts));
    say("built the %s on the %s: %llu cells or nodes, %.2f references per triangle, %.1f MiB, in %.1f ms",
        structure_name(structure).c_str(), other->stats.built_on == "gpu" ? "device" : "host",
        (unsigned long long)other->stats.nodes,
        other->stats.refs_per_triangle(scene.triangle_count()), double(other->stats.bytes) / (1 << 20),
        other->stats.build_ms);
    build_ms = other->stats.build_ms;
  }
  const GpuBvh& traced = bvh ? bvh->gpu : other->gpu;
  GpuShading shading = upload_shading(context, scene, settings);
  say("%s", shading.lighting.summary.c_str());
  if (!tests.exact())
    say("traversal tests: %s triangles, %s boxes (not the exact ones: rays may leak)",
        triangle_test_name(tests.triangle).c_str(), box_test_name(tests.box).c_str());
  RenderPass pass(context, tests);
  gpu::DisplayPush display = tone_map_push(tone);
  nlohmann::json records = nlohmann::json::array();
  for (uint32_t frame = 0; frame < frames; ++frame) {
    const std::string path = frame_path(output, frame, frames);
    const CameraChoice camera = turntable_frame(start, frame, frames);
    say("camera (%s): %s", camera.source.c_str(), describe_camera(camera).c_str());
    if (frames > 1) say("frame %u of %u: %s", frame + 1, frames, path.c_str());
    gpu::RenderParams params =
        make_render_params(camera.camera, settings, scene.bounds(), traced.node_count, shading.lighting);
    ProgressBar bar(settings.spp, !quiet());
    Stopwatch render_time;
    RenderOutput out = pass.render(traced, shading, params, settings.dispatch_ray_budget,
                                   [&](const RenderProgress& p) { bar.update(p); }, png ? &display : nullptr,
                                   &interrupt.flag());
    bar.finish();
    if (out.interrupted)
      std::printf("%s: interrupted by %s after %llu dispatches: the image holds %u to %u of %u samples per pixel\n",
                  path.c_str(), interrupt.signal_name(), (unsigned long long)out.dispatches, out.spp_min, out.spp_max,
                  settings.spp);
    double render_ms = render_time.ms();
    if (out.stats.stack_overflows)
      throw Error(std::to_string(out.stats.stack_overflows) + " rays overflowed the traversal stack");

    if (png) write_png_rgba8(path, out.image.width, out.image.height, out.display);
    else if (!aovs.empty() && is_exr_path(path)) write_layered_exr(path, out, aovs);
    else write_image(path, out.image);
    for (Aov aov : aovs) {
      std::string aov_path = aov_output_path(path, aov);
      write_aov_image(aov_path, aov_image(out, aov));
      say("wrote %s", aov_path.c_str());
    }
    // Mrays/s: rays traced (as the shader counts them) per second of GPU
    // time, or of wall time without timestamps; the progress line's figure.
    double rays = double(out.rays());
    double mrays = out.gpu_ms > 0 ? rays / (out.gpu_ms * 1e3) : rays / (render_ms * 1e3);
    double nodes_per_ray = rays > 0 ? double(out.nodes_visited()) / rays : 0.0;
    double tris_per_ray = rays > 0 ? double(out.tris_tested()) / rays : 0.0;
    records.push_back({{"scene", scene.source},
                       {"output", path},
                       {"device", context.info().name},
                       {"triangles", scene.triangle_count()},
                       {"builder", builder_name(builder)},
                       {"structure", structure_name(structure)},
                       {"layout", layout_name(layout)},
                       {"tri_test", triangle_test_name(tests.triangle)},
                       {"box_test", box_test_name(tests.box)},
                       {"width", settings.width},
                       {"height", settings.height},
                       {"spp", settings.spp},
                       {"samples_done", out.samples_done},
                       {"spp_min", out.spp_min},
                       {"spp_max", out.spp_max},
                       {"interrupted", out.interrupted},
                       {"sampler", sampler_name(settings.sampler)},
                       {"filter", filter_name(settings.filter)},
                       {"seed", settings.seed},
                       {"ao", settings.ao_samples},
                       {"shadows", settings.shadows},
                       {"camera", camera_json(camera)},
                       {"render_ms", render_ms},
                       {"gpu_ms", out.gpu_ms},
                       {"dispatches", out.dispatches},
                       {"primary_rays", out.primary_rays()},
                       {"shadow_rays", out.shadow_rays()},
                       {"ao_rays", out.ao_rays()},
                       {"bounce_rays", out.bounce_rays()},
                       {"integrator", integrator_name(settings.integrator)},
                       {"mrays", mrays},
                       {"nodes_per_ray", nodes_per_ray},
                       {"tris_per_ray", tris_per_ray},
                       {"build_ms", build_ms}});
    const std::string spp_text = !out.interrupted ? std::to_string(settings.spp) + " spp"
                                 : (out.spp_min == out.spp_max ? std::to_string(out.spp_min)
                                                               : std::to_string(out.spp_min) + "-" +
                                                                     std::to_string(out.spp_max)) +
                                       " of " + std::to_string(settings.spp) + " spp (interrupted)";
    std::printf("%s: %ux%u, %s (%s, %s filter), %.0f ms render (%.1f ms GPU, %llu dispatches), "
                "%.2f Mrays/s (%.2f M primary, %.2f M bounce, %.2f M shadow, %.2f M AO rays), %.1f nodes and %.1f "
                "triangles per ray, total %.1f ms\n",
                path.c_str(), settings.width, settings.height, spp_text.c_str(), sampler_name(settings.sampler).c_str(),
                filter_name(settings.filter).c_str(), render_ms, out.gpu_ms, (unsigned long long)out.dispatches,
                mrays, out.primary_rays() / 1e6, out.bounce_rays() / 1e6, out.shadow_rays() / 1e6,
                out.ao_rays() / 1e6, nodes_per_ray, tris_per_ray, total.ms());
    if (interrupt.signal() != 0) break;  // no further frames after a signal
  }
  if (auto json_path = args.value("--json")) {
    // One render: its object; a turntable: an array of one object per frame.
    write_text_file(*json_path, (records.size() == 1 && frames == 1 ? records[0] : records).dump(2) + "\n");
  }
  return interrupt.signal() != 0 ? 128 + interrupt.signal() : 0;
}

}  // namespace vkrt::cli
