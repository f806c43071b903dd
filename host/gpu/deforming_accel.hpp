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

#include "gpu/build_bvh.hpp"
#include "gpu/bvh_sah_pass.hpp"
#include "gpu/level_refit.hpp"
#include "gpu/pose_pass.hpp"
#include "scene/deformation.hpp"

namespace vkrt {

inline constexpr double DEFAULT_REBUILD_RATIO = 1.2;

// What one update did and what each step took (ms). GPU figures are
// timestamps; host figures wall time.
struct FrameUpdate {
  double time = 0;           // the animation time posed, seconds
  double evaluate_ms = 0;    // host: the animation's curves, node transforms, joint matrices
  double upload_ms = 0;      // host: the pose's matrices and weights to the device
  double pose_gpu_ms = 0;    // skinning and morphing
  double refit_gpu_ms = 0;   // the refit (every frame: it decides whether to rebuild)
  double sah_gpu_ms = 0;     // the refitted tree's SAH cost (gpu/bvh_sah_pass.hpp), and a rebuilt one's
  double sah_ms = 0;         // host: that step's wall time (submit, wait, the partials added)
  bool rebuilt = false;
  double rebuild_gpu_ms = 0; // the rebuild, on frames that rebuild
  double levels_ms = 0;      // host: the rebuilt tree's nodes ordered by height, for its refits
  double sah = 0;            // the tree's SAH cost after the update
  double built_sah = 0;      // its cost when it was last built
  double gpu_ms() const { return pose_gpu_ms + refit_gpu_ms + sah_gpu_ms + rebuild_gpu_ms; }
};

class DeformingAccel {
 public:
  // Builds the tree of the pose at `time` with `builder` (a GPU builder:
  // the refit follows the GPU builders' parent links).
  DeformingAccel(Context& context, const Deformation& deformation, BuilderKind builder, double time,
                 double rebuild_ratio = DEFAULT_REBUILD_RATIO, const std::string& source = "");
  FrameUpdate update(double time);
  // Each pose also writes the posed unit normals, 3 per triangle in scene
  // order, into `corner_normals` (the renderer's shading normals; a
  // deformation with normals only); null: not.
  void set_corner_normals(const Buffer* corner_normals) { corner_normals_ = corner_normals; }
  // A tree built afresh for the current pose (what the rule's rebuild
  // does), for comparisons; the current tree is kept.
  BuiltBvh build_current();

  const GpuAccel& accel() const { return built_.gpu; }
  // The posed triangles in the tree's leaf order, each primitive id in v0.w.
  const Buffer& triangles() const { return built_.gpu.triangles; }
  double sah_at_build() const { return built_sah_; }
  uint32_t rebuilds() const { return rebuilds_; }
  // The update's own kernels (pose, gather, level refit, SAH) compiled ahead, in
  // parallel, by the constructor where the driver compiles at first dispatch
  // and Mesa's cache lacks them (lavapipe: once per cache), and the time.
  uint32_t kernels_compiled() const { return kernels_compiled_; }
  double compile_ms() const { return compile_ms_; }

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
