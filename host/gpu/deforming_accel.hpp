// A deforming scene's BVH, updated each frame (issue 23, item 5; docs/bvh.md
// "Deforming scenes"): the host evaluates the animation (Deformation::
// pose_at), the pose pass moves the vertices on the GPU and gathers the
// triangles straight into the tree's leaf order, and the tree built at the
// last rebuild is refitted to them (its topology kept, its boxes
// recomputed level by level: gpu/level_refit.hpp). The refitted tree's SAH
// cost (computed on the GPU: gpu/bvh_sah_pass.hpp) is then compared with its
// cost when it was built: past `rebuild_ratio` times
// that (the rule `vkrt bench --refit` measures; default 1.2), the frame
// rebuilds the tree from the posed triangles instead, and the ratio starts
// again from the new tree's cost. One level: a rigid instance's motion is
// posed by the same pass (its node's matrix), not by a top level.
#pragma once
#include <memory>
#include <string>

#include "gpu/animated_accel.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/bvh_sah_pass.hpp"
#include "gpu/level_refit.hpp"
#include "gpu/pose_pass.hpp"
#include "scene/deformation.hpp"

namespace vkrt {

inline constexpr double DEFAULT_REBUILD_RATIO = 1.2;

class DeformingAccel : public AnimatedAccel {
 public:
  // Builds the tree of the pose at `time` with `builder` (a GPU builder:
  // the refit follows the GPU builders' parent links).
  DeformingAccel(Context& context, const Deformation& deformation, BuilderKind builder, double time,
                 double rebuild_ratio = DEFAULT_REBUILD_RATIO, const std::string& source = "");
  FrameUpdate update(double time) override;
  // Each pose also writes the posed unit normals, 3 per triangle in scene
  // order, into `corner_normals` (the renderer's shading normals; a
  // deformation with normals only); null: not.
  void set_corner_normals(const Buffer* corner_normals) { corner_normals_ = corner_normals; }
  // A tree built afresh for the current pose (what the rule's rebuild
  // does), for comparisons; the current tree is kept.
  BuiltBvh build_current();

  const GpuAccel& accel() const override { return built_.gpu; }
  // The posed triangles in the tree's leaf order, each primitive id in v0.w.
  const Buffer& triangles() const { return built_.gpu.triangles; }
  double sah_at_build() const { return built_sah_; }
  uint32_t rebuilds() const override { return rebuilds_; }
  // The update's own kernels (pose, gather, level refit, SAH) compiled ahead, in
  // parallel, by the constructor where the driver compiles at first dispatch
  // and Mesa's cache lacks them (lavapipe: once per cache), and the time.
  uint32_t kernels_compiled() const override { return kernels_compiled_; }
  double compile_ms() const override { return compile_ms_; }

 private:
  // The current tree's SAH cost; its GPU and wall times added to u's.
  double sah_now(FrameUpdate* u = nullptr);
  Context& context_;
  const Deformation& deformation_;
  BuilderKind builder_;
  double rebuild_ratio_;
  std::string source_;
  PosePass pose_;
  PoseInputs inputs_;
  Buffer triangles_;  // scene order: a rebuild's input
  DeformPose pose_now_;  // the pose of the last update
  const Buffer* corner_normals_ = nullptr;
  BuiltBvh built_;
  LevelRefitPass refit_;
  BvhSahPass sah_;
  RefitLevels levels_;
  double built_sah_ = 0;
  uint32_t rebuilds_ = 0;
  uint32_t kernels_compiled_ = 0;
  double compile_ms_ = 0;
};

}  // namespace vkrt
