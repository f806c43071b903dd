#include "cli/bench_animation.hpp"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "bvh/metrics.hpp"
#include "check.hpp"
#include "cli/bench_records.hpp"
#include "cli/common.hpp"
#include "gpu/deforming_accel.hpp"
#include "gpu/rigid_instances.hpp"
#include "gpu/two_level_accel.hpp"
#include "gpu/trace_pass.hpp"
#include "render/camera_setup.hpp"
#include "render/cpu_render.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/instances.hpp"
#include "triangle.h"
#include "util/summary.hpp"

namespace vkrt::cli {
namespace {

using nlohmann::json;

// The largest |GPU - double| of any corner, in float ulps of the corner's
// magnitude (its largest component).
double pose_error_ulps(Context& context, const DeformingAccel& accel, const Deformation& d, const DeformPose& pose) {
  const std::vector<glm::dvec3> want = pose_corners(d, pose);
  const auto got = download<gpu::GpuTriangle>(context, accel.triangles(), d.triangle_count());  // leaf order
  double worst = 0;
  for (size_t i = 0; i < got.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const glm::vec4& g = k == 0 ? got[i].v0 : k == 1 ? got[i].v1 : got[i].v2;
      const size_t prim = glm::floatBitsToUint(got[i].v0.w);
      CHECK(prim < d.triangle_count());
      const glm::dvec3 w = want[3 * prim + size_t(k)];
      const double m = std::max({std::abs(w.x), std::abs(w.y), std::abs(w.z), double(FLT_MIN)});
      const double ulp = std::ldexp(1.0, std::ilogb(m) - 23);
      const glm::dvec3 e = glm::abs(glm::dvec3(glm::vec3(g)) - w);
      worst = std::max(worst, std::max({e.x, e.y, e.z}) / ulp);
    }
  return worst;
}

size_t differing_hits(const std::vector<Hit>& a, const std::vector<Hit>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i].prim != b[i].prim;
  return n;
}

double median_of(const json& frames, const char* key) {
  std::vector<double> v;
  for (const json& f : frames) v.push_back(f[key].get<double>());
  return summarize(v).median;
}

// A file whose animation moves instances only, in two levels (gpu/
// rigid_instances.hpp): per frame the host's evaluation and the top
// level's rebuild, against a full LBVH build of the same frame flattened,
// and the primary rays' Mrays/s through both and whether they hit alike.
json bench_rigid(Context& context, const AnimationBench& b, const Scene& scene, double load_ms) {
  const Deformation& d = *scene.deformation;
  const double t0 = b.first_frame / b.fps;
  if (b.rule_given || !b.check_pose)
    say("note: --rebuild-at and --no-pose-check are the one-level update's (no vertex is posed, no tree refitted "
        "here); --instances flatten plays the file as one level");
  say("loaded %s: %llu triangles, %zu instances of %zu meshes moving rigidly, %s (%.6g to %.6g s) in %.0f ms",
      b.path.c_str(), (unsigned long long)scene.instances->triangle_count(), scene.instances->instances.size(),
      scene.instances->meshes.size(), d.animation.c_str(), d.start, d.end, load_ms);
  auto two = std::make_shared<TwoLevelBuild>(build_two_level(context, *scene.instances, b.builder, Accel::Bvh2));
  RigidInstancesAccel accel(context, d, *scene.instances, two, t0);
  InstancedGeometry posed = *scene.instances;  // each frame's instances, for the flattened build
  const Bounds first = instanced_bounds(posed);
  const Camera camera = frame_camera(first, DEFAULT_YFOV, float(b.width) / float(b.height));
  const std::vector<Ray> rays = camera_rays(make_render_params(camera, b.width, b.height, LightSetup{}, 0));
  TracePass tracer(context, IntersectTests{});
  tracer.trace(accel.accel(), rays, false);  // a warm-up: the first dispatch's pipeline made
  std::printf("%s: %s, %llu triangles in %zu instances moving rigidly, frames %u to %u at %.6g fps, %s; each frame "
              "rebuilds the top level\n",
              b.path.c_str(), d.animation.c_str(), (unsigned long long)scene.instances->triangle_count(),
              scene.instances->instances.size(), b.first_frame, b.last_frame, b.fps, builder_name(b.builder).c_str());
  std::printf("%6s %8s %8s %8s %8s %8s %9s %9s %7s\n", "frame", "t s", "eval ms", "top GPU", "hidden", "LBVH ms",
              "Mrays 2L", "Mrays 1L", "differ");
  json frames = json::array();
  for (uint32_t f = b.first_frame + 1; f <= b.last_frame; ++f) {
    const double t = f / b.fps;
    say("frame %u of %u to %u (t = %.4g s)", f, b.first_frame + 1, b.last_frame, t);
    const FrameUpdate u = accel.update(t);
    // The same frame flattened and built by the LBVH builder (not kept).
    Scene flat;
    flat.source = b.path;
    posed.instances = accel.instances();
    flat.positions = flatten_instances(posed);
    flat.material_ids.assign(flat.positions.size() / 3, 0);
    const BuiltBvh fresh = build_bvh(context, flat, BuilderKind::Lbvh30);
    const TraceResult two_level = tracer.trace(accel.accel(), rays, false);
    const TraceResult one_level = tracer.trace(fresh.gpu, rays, false);
    json r = {{"frame", f},
              {"time", t},
              {"evaluate_ms", u.evaluate_ms},
              {"top_gpu_ms", u.top_gpu_ms},
              {"top_wall_ms", u.top_wall_ms},
              {"hidden", u.hidden},
              {"update_gpu_ms", u.gpu_ms()},
              {"lbvh_gpu_ms", fresh.gpu_ms},
              {"update_over_lbvh", fresh.gpu_ms > 0 ? u.gpu_ms() / fresh.gpu_ms : 0.0},
              {"mrays_two_level", two_level.gpu_ms > 0 ? rays.size() / (two_level.gpu_ms * 1e3) : 0.0},
              {"mrays_flattened", one_level.gpu_ms > 0 ? rays.size() / (one_level.gpu_ms * 1e3) : 0.0},
              {"hits_differing", differing_hits(two_level.hits, one_level.hits)}};
    std::printf("%6u %8.4g %8.2f %8.2f %8u %8.2f %9.2f %9.2f %7zu\n", f, t, u.evaluate_ms, u.top_gpu_ms, u.hidden,
                fresh.gpu_ms, r["mrays_two_level"].get<double>(), r["mrays_flattened"].get<double>(),
                r["hits_differing"].get<size_t>());
    frames.push_back(std::move(r));
  }
  json rec = base_record(scene, builder_name(b.builder), "gpu", context);
  rec["mode"] = "animation";
  rec["levels"] = 2;
  rec["animation"] = d.animation;
  rec["frames"] = {b.first_frame, b.last_frame};
  rec["fps"] = b.fps;
  rec["instances"] = scene.instances->instances.size();
  rec["triangles"] = scene.instances->triangle_count();
  if (!frames.empty()) {
    for (const char* key : {"evaluate_ms", "top_gpu_ms", "top_wall_ms", "update_gpu_ms", "lbvh_gpu_ms", "update_over_lbvh",
                            "mrays_two_level", "mrays_flattened"})
      rec[std::string(key) + "_median"] = median_of(frames, key);
    size_t differ = 0;
    for (const json& f : frames) differ += f["hits_differing"].get<size_t>();
    rec["hits_differing"] = differ;
    std::printf("medians: update %.2f ms GPU (the top level over %zu instances) against a full LBVH build of the "
                "flattened frame %.2f ms = %.4fx; Mrays/s %.2f two levels, %.2f flattened; %zu hits differ\n",
                rec["update_gpu_ms_median"].get<double>(), scene.instances->instances.size(),
                rec["lbvh_gpu_ms_median"].get<double>(), rec["update_over_lbvh_median"].get<double>(),
                rec["mrays_two_level_median"].get<double>(), rec["mrays_flattened_median"].get<double>(), differ);
  }
  rec["per_frame"] = std::move(frames);
  return rec;
}

}  // namespace

json bench_animation(Context& context, const AnimationBench& b) {
  GltfLoadOptions options;
  options.animation = b.animation;
  options.deformation = true;
  options.instances = b.instances;  // auto: kept for a file that moves instances only
  const double t0 = b.first_frame / b.fps;
  Stopwatch load_watch;
  const Scene scene = load_gltf(b.path, options);
  if (!scene.deformation) throw Error(b.path + ": bench --animation plays an animation, and the file has none");
  const Deformation& d = *scene.deformation;
  if (scene.instances && d.rigid()) return bench_rigid(context, b, scene, load_watch.ms());
  say("loaded %s: %u triangles, %u skinned and %u morphed instances, %s (%.6g to %.6g s) in %.0f ms", b.path.c_str(),
      d.triangle_count(), d.skinned_instances, d.morphed_instances, d.animation.c_str(), d.start, d.end,
      load_watch.ms());
  say("preparing the per-frame update: the first pose and build (the update's kernels compile once per "
      "Mesa cache)");
  DeformingAccel accel(context, d, b.builder, t0, b.rebuild_ratio, b.path);
  if (accel.kernels_compiled())
    say("compiled %u kernels of the update in %.0f ms", accel.kernels_compiled(), accel.compile_ms());
  // The primary rays of the first frame's framing, kept for every frame.
  Bounds first;
  for (const glm::dvec3& p : pose_corners(d, d.pose_at(t0))) first.grow(glm::vec3(p));
  const Camera camera = frame_camera(first, DEFAULT_YFOV, float(b.width) / float(b.height));
  const std::vector<Ray> rays = camera_rays(make_render_params(camera, b.width, b.height, LightSetup{}, 0));
  TracePass tracer(context, IntersectTests{});
  std::printf("%s: %s, %u triangles, frames %u to %u at %.6g fps, %s; rule: rebuild when the refitted tree's SAH "
              "cost exceeds %.2fx its cost when built\n",
              b.path.c_str(), d.animation.c_str(), d.triangle_count(), b.first_frame, b.last_frame, b.fps,
              builder_name(b.builder).c_str(), b.rebuild_ratio);
  std::printf("%6s %8s %8s %8s %8s %8s %7s %8s %8s %9s %9s %7s %6s\n", "frame", "t s", "eval ms", "pose ms",
              "refit ms", "rule", "SAH/blt", "SAH/new", "LBVH ms", "Mrays upd", "Mrays new", "differ",
              b.check_pose ? "ulps" : "");
  json frames = json::array();
  for (uint32_t f = b.first_frame + 1; f <= b.last_frame; ++f) {
    const double t = f / b.fps;
    say("frame %u of %u to %u (t = %.4g s)", f, b.first_frame + 1, b.last_frame, t);
    const FrameUpdate u = accel.update(t);
    // The full rebuild of the same posed triangles, for comparison (not kept).
    const BuiltBvh fresh = accel.build_current();
    const double fresh_sah = compute_metrics(download_bvh(context, fresh.gpu)).sah_cost;
    const TraceResult updated = tracer.trace(accel.accel(), rays, false);
    const TraceResult rebuilt = tracer.trace(fresh.gpu, rays, false);
    json r = {{"frame", f},
              {"time", t},
              {"evaluate_ms", u.evaluate_ms},
              {"upload_ms", u.upload_ms},
              {"pose_gpu_ms", u.pose_gpu_ms},
              {"refit_gpu_ms", u.refit_gpu_ms},
              {"rebuilt", u.rebuilt},
              {"rebuild_gpu_ms", u.rebuild_gpu_ms},
              {"update_gpu_ms", u.gpu_ms()},
              {"sah_gpu_ms", u.sah_gpu_ms},
              {"sah_ms", u.sah_ms},
              {"sah", u.sah},
              {"sah_over_built", u.sah / u.built_sah},
              {"sah_over_rebuild", u.sah / fresh_sah},
              {"lbvh_gpu_ms", fresh.gpu_ms},
              {"update_over_lbvh", fresh.gpu_ms > 0 ? u.gpu_ms() / fresh.gpu_ms : 0.0},
              {"mrays_updated", updated.gpu_ms > 0 ? rays.size() / (updated.gpu_ms * 1e3) : 0.0},
              {"mrays_rebuilt", rebuilt.gpu_ms > 0 ? rays.size() / (rebuilt.gpu_ms * 1e3) : 0.0},
              {"hits_differing", differing_hits(updated.hits, rebuilt.hits)}};
    if (b.check_pose) r["pose_error_ulps"] = pose_error_ulps(context, accel, d, d.pose_at(t));
    std::printf("%6u %8.4g %8.2f %8.2f %8.2f %8s %7.3f %8.3f %8.2f %9.2f %9.2f %7zu %6s\n", f, t, u.evaluate_ms,
                u.pose_gpu_ms, u.refit_gpu_ms, u.rebuilt ? "rebuild" : "refit", u.sah / u.built_sah, u.sah / fresh_sah,
                fresh.gpu_ms, r["mrays_updated"].get<double>(), r["mrays_rebuilt"].get<double>(),
                r["hits_differing"].get<size_t>(),
                b.check_pose ? std::to_string(int(std::ceil(r["pose_error_ulps"].get<double>()))).c_str() : "");
    frames.push_back(std::move(r));
  }
  json rec = base_record(scene, builder_name(b.builder), "gpu", context);
  rec["mode"] = "animation";
  rec["animation"] = d.animation;
  rec["frames"] = {b.first_frame, b.last_frame};
  rec["fps"] = b.fps;
  rec["rebuild_at"] = b.rebuild_ratio;
  rec["rebuilds"] = accel.rebuilds();
  rec["skinned_instances"] = d.skinned_instances;
  rec["morphed_instances"] = d.morphed_instances;
  if (!frames.empty()) {
    for (const char* key : {"evaluate_ms", "pose_gpu_ms", "refit_gpu_ms", "sah_gpu_ms", "sah_ms", "update_gpu_ms",
                            "lbvh_gpu_ms", "update_over_lbvh", "sah_over_built", "sah_over_rebuild", "mrays_updated",
                            "mrays_rebuilt"})
      rec[std::string(key) + "_median"] = median_of(frames, key);
    double worst = 0;
    size_t differ = 0;
    for (const json& f : frames) {
      if (f.contains("pose_error_ulps")) worst = std::max(worst, f["pose_error_ulps"].get<double>());
      differ += f["hits_differing"].get<size_t>();
    }
    if (b.check_pose) rec["pose_error_ulps_max"] = worst;
    rec["hits_differing"] = differ;
    std::printf("medians: update %.2f ms GPU (pose %.2f + refit %.2f + SAH %.2f, rebuilds %u of %zu frames) "
                "against a full LBVH build %.2f ms = %.3fx; SAH %.3fx a rebuild's; Mrays/s %.2f updated, %.2f "
                "rebuilt; %zu hits differ%s\n",
                rec["update_gpu_ms_median"].get<double>(), rec["pose_gpu_ms_median"].get<double>(),
                rec["refit_gpu_ms_median"].get<double>(), rec["sah_gpu_ms_median"].get<double>(), accel.rebuilds(),
                frames.size(),
                rec["lbvh_gpu_ms_median"].get<double>(), rec["update_over_lbvh_median"].get<double>(),
                rec["sah_over_rebuild_median"].get<double>(), rec["mrays_updated_median"].get<double>(),
                rec["mrays_rebuilt_median"].get<double>(), differ,
                b.check_pose ? ("; pose within " + std::to_string(int(std::ceil(worst))) +
                                " ulp of the double pose")
                                   .c_str()
                             : "");
  }
  rec["per_frame"] = std::move(frames);
  return rec;
}

}  // namespace vkrt::cli
