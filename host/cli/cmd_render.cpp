// vkrt render: supersampled shading with shadows (and AO), PNG or float
// output, optional AOVs, progress on stderr.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/progress_bar.hpp"
#include "cli/render_options.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/render_pass.hpp"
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

}  // namespace

int run_render(int argc, char** argv) {
  std::set<std::string> valued = render_valued_options();
  valued.insert({"-o", "--width", "--height", "--builder", "--aov", "--exposure", "--tonemap", "--json"});
  std::set<std::string> flags = render_flags();
  flags.insert("--quiet");
  Args args(argc, argv, 2, with_common_valued(valued), with_common_flags(flags));
  if (args.positional().size() > 1) throw Error("render takes at most one scene");
  std::string scene_path = args.positional().empty() ? "" : args.positional()[0];
  std::string output = args.value_or("-o", "out/render.png");
  RenderSettings settings = parse_settings(args);
  std::vector<Aov> aovs = parse_aovs(args.value_or("--aov", ""));
  settings.aovs = !aovs.empty();
  ToneMap tone{parse_tone_curve(args.value_or("--tonemap", "clamp")), args.float_or("--exposure", 0.0f, -64.0f, 64.0f)};
  check_image_path(output);
  BuilderKind builder = parse_builder(args.value_or("--builder", builder_name(DEFAULT_BUILDER)));

  Stopwatch total;
  Scene scene = load_scene_logged(scene_path, args);
  Context context(context_options(args));
  BuiltBvh bvh = build_bvh(context, scene, builder);
  std::fprintf(stderr, "vkrt: built %s BVH on %s: %u nodes in %.1f ms\n", builder_name(builder).c_str(),
               context.info().name.c_str(), bvh.gpu.node_count, bvh.host_ms);
  GpuShading shading = upload_shading(context, scene, settings);
  std::fprintf(stderr, "vkrt: %s\n", shading.lighting.summary.c_str());
  gpu::RenderParams params =
      make_render_params(scene_camera(scene), settings, scene.bounds(), bvh.gpu.node_count, shading.lighting);
  RenderPass pass(context);
  ProgressBar bar(settings.spp, !args.flag("--quiet"));
  Stopwatch render_time;
  // A PNG is the display pass's 8-bit output, as the viewer shows it.
  bool png = is_png_path(output);
  if (png && settings.view_mode != gpu::VIEW_SHADED)
    throw Error("--view " + view_mode_name(settings.view_mode) + " is for vkrt view and float outputs (.exr, .pfm)");
  gpu::DisplayPush display = tone_map_push(tone);
  RenderOutput out = pass.render(bvh.gpu, shading, params, settings.dispatch_ray_budget,
                                 [&](const RenderProgress& p) { bar.update(p); }, png ? &display : nullptr);
  bar.finish();
  double render_ms = render_time.ms();
  if (out.stats.stack_overflows)
    throw Error(std::to_string(out.stats.stack_overflows) + " rays overflowed the traversal stack");

  std::filesystem::path path(output);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  if (png) write_png_rgba8(output, out.image.width, out.image.height, out.display);
  else if (!aovs.empty() && is_exr_path(output)) write_layered_exr(output, out, aovs);
  else write_image(output, out.image);
  for (Aov aov : aovs) {
    std::string aov_path = aov_output_path(output, aov);
    write_aov_image(aov_path, aov_image(out, aov));
    std::fprintf(stderr, "vkrt: wrote %s\n", aov_path.c_str());
  }
  double rays = double(out.rays());
  double mrays = out.gpu_ms > 0 ? rays / (out.gpu_ms * 1e3) : rays / (render_ms * 1e3);
  double nodes_per_ray = rays > 0 ? double(out.nodes_visited()) / rays : 0.0;
  double tris_per_ray = rays > 0 ? double(out.tris_tested()) / rays : 0.0;
  if (auto json_path = args.value("--json")) {
    nlohmann::json j = {{"scene", scene.source},
                        {"output", output},
                        {"device", context.info().name},
                        {"triangles", scene.triangle_count()},
                        {"builder", builder_name(builder)},
                        {"width", settings.width},
                        {"height", settings.height},
                        {"spp", settings.spp},
                        {"sampler", sampler_name(settings.sampler)},
                        {"filter", filter_name(settings.filter)},
                        {"seed", settings.seed},
                        {"ao", settings.ao_samples},
                        {"shadows", settings.shadows},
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
                        {"build_ms", bvh.host_ms}};
    std::ofstream f(*json_path);
    f << j.dump(2) << "\n";
    if (!f) throw Error(*json_path + ": cannot write");
  }
  std::printf("%s: %ux%u, %u spp (%s, %s filter), %.0f ms render (%.1f ms GPU, %llu dispatches), "
              "%.2f Mrays/s (%.2f M primary, %.2f M bounce, %.2f M shadow, %.2f M AO rays), %.1f nodes and %.1f triangles per ray, "
              "total %.1f ms\n",
              output.c_str(), settings.width, settings.height, settings.spp, sampler_name(settings.sampler).c_str(),
              filter_name(settings.filter).c_str(), render_ms, out.gpu_ms, (unsigned long long)out.dispatches,
              mrays, out.primary_rays() / 1e6, out.bounce_rays() / 1e6, out.shadow_rays() / 1e6, out.ao_rays() / 1e6,
              nodes_per_ray,
              tris_per_ray, total.ms());
  return 0;
}

}  // namespace vkrt::cli
