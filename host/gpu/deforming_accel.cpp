#include "gpu/deforming_accel.hpp"

#include <chrono>

#include "check.hpp"
#include "gpu/kernel_cache.hpp"

namespace vkrt {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

DeformingAccel::DeformingAccel(Context& context, const Deformation& deformation, BuilderKind builder, double time,
                               double rebuild_ratio, const std::string& source)
    : context_(context),
      deformation_(deformation),
      builder_(builder),
      rebuild_ratio_(rebuild_ratio),
      source_(source),
      pose_(context),
      refit_(context),
      sah_(context) {
  if (!is_gpu_builder(builder))
    throw Error(source + ": a deforming scene is refitted, which needs a GPU builder (" + builder_name(builder) +
                " is a CPU one)");
  if (deformation.triangle_count() == 0) throw Error(source + ": the deforming scene has no triangles");
  const auto start = std::chrono::steady_clock::now();
  const PipelineDesc own[] = {describe(pose_.vertices_pipeline()), describe(pose_.gather_pipeline()),
                              describe(refit_.pipeline()), describe(sah_.pipeline())};
  kernels_compiled_ = warm_up_pipelines(context, own);
  compile_ms_ = ms_since(start);
  inputs_ = pose_.upload(deformation);
  triangles_ = make_triangle_buffer(context, deformation.triangle_count());
  pose_now_ = deformation.pose_at(time);
  built_ = build_current();
  levels_ = make_refit_levels(context_, built_.gpu);
  built_sah_ = sah_now();
  // The refit's and the leaf-order gather's pipelines made (compiled, on
  // lavapipe) here rather than in the first update; the tree is unchanged.
  pose_.pose(inputs_, pose_now_, built_.gpu.triangles, &built_.refit_topology->prim_ids);
  refit_.refit(built_.gpu, levels_);
}

BuiltBvh DeformingAccel::build_current() {
  pose_.pose(inputs_, pose_now_, triangles_);  // the build's input, in scene order
  return build_gpu_bvh(context_, triangles_, deformation_.triangle_count(), builder_, source_, nullptr, true);
}

double DeformingAccel::sah_now(FrameUpdate* u) {
  const auto start = std::chrono::steady_clock::now();
  const BvhSahCost c = sah_.cost(built_.gpu);
  if (u) {
    u->sah_gpu_ms += c.gpu_ms;
    u->sah_ms += ms_since(start);
  }
  return c.cost;
}

FrameUpdate DeformingAccel::update(double time) {
  FrameUpdate u;
  u.time = time;
  auto start = std::chrono::steady_clock::now();
  pose_now_ = deformation_.pose_at(time);
  u.evaluate_ms = ms_since(start);
  const PoseTiming posed =
      pose_.pose(inputs_, pose_now_, built_.gpu.triangles, &built_.refit_topology->prim_ids, corner_normals_);
  u.upload_ms = posed.upload_ms;
  u.pose_gpu_ms = posed.gpu_ms;
  u.refit_gpu_ms = refit_.refit(built_.gpu, levels_);
  u.sah = sah_now(&u);
  u.built_sah = built_sah_;
  if (u.sah > rebuild_ratio_ * built_sah_) {
    built_ = build_current();
    u.rebuilt = true;
    u.rebuild_gpu_ms = built_.gpu_ms;  // the scene-order gather not counted: the pose pass could write both
    start = std::chrono::steady_clock::now();
    levels_ = make_refit_levels(context_, built_.gpu);
    u.levels_ms = ms_since(start);
    built_sah_ = u.sah = sah_now(&u);  // the new tree's: the rule's next reference
    u.built_sah = built_sah_;
    ++rebuilds_;
  }
  return u;
}

}  // namespace vkrt
