// A two-level scene whose animation moves instances rigidly (no skin, no
// morph target: Deformation::rigid), played frame by frame (issue 23, item
// 5: rigid motion changes only the top level; docs/bvh.md "Deforming
// scenes"): the host evaluates the animation (Deformation::pose_at) into
// each instance's object-to-world transform (its matrix slot), and the top
// level is rebuilt on the GPU over the instances' new world boxes, into its
// own buffers (update_top_level), the bottom levels untouched.
#pragma once
#include <memory>
#include <vector>

#include "gpu/animated_accel.hpp"
#include "gpu/two_level_accel.hpp"
#include "scene/deformation.hpp"
#include "scene/instances.hpp"

namespace vkrt {

class RigidInstancesAccel : public AnimatedAccel {
 public:
  // `build`: the two levels of `geometry` (the scene's instances, their
  // transforms those of some pose), updated in place by every update;
  // posed at `time` here. `deformation` and `geometry` (the scene's) must
  // outlive it; only the instances' transforms are kept here. Throws for a
  // deformation that is not rigid or whose instances are not the geometry's.
  RigidInstancesAccel(Context& context, const Deformation& deformation, const InstancedGeometry& geometry,
                      std::shared_ptr<TwoLevelBuild> build, double time);
  FrameUpdate update(double time) override;
  const GpuAccel& accel() const override { return build_->accel; }
  uint32_t rebuilds() const override { return 0; }
  uint32_t kernels_compiled() const override { return 0; }  // the LBVH's, compiled by the build
  double compile_ms() const override { return 0; }
  // The instances at the last pose (their transforms), as traced.
  const std::vector<MeshInstance>& instances() const { return instances_; }

 private:
  Context& context_;
  const Deformation& deformation_;
  const InstancedGeometry& geometry_;
  std::vector<MeshInstance> instances_;
  std::shared_ptr<TwoLevelBuild> build_;
};

}  // namespace vkrt
