#include "gpu/rigid_instances.hpp"

#include <chrono>
#include <string>

#include "check.hpp"

namespace vkrt {

namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

RigidInstancesAccel::RigidInstancesAccel(Context& context, const Deformation& deformation,
                                         const InstancedGeometry& geometry, std::shared_ptr<TwoLevelBuild> build,
                                         double time)
    : context_(context),
      deformation_(deformation),
      geometry_(geometry),
      instances_(geometry.instances),
      build_(std::move(build)) {
  CHECK_MSG(build_ && build_->accel.top, "RigidInstancesAccel: no two-level build");
  if (!deformation.rigid())
    throw Error("two-level playback: the animation deforms meshes (skins or morph targets); it plays as one level");
  if (deformation.instance_slots.size() != instances_.size())
    throw Error("two-level playback: the animation's " + std::to_string(deformation.instance_slots.size()) +
                " instances are not the scene's " + std::to_string(instances_.size()));
  update(time);
}

FrameUpdate RigidInstancesAccel::update(double time) {
  FrameUpdate u;
  u.time = time;
  const auto start = std::chrono::steady_clock::now();
  const DeformPose pose = deformation_.pose_at(time);
  for (size_t i = 0; i < instances_.size(); ++i) {
    const uint32_t slot = deformation_.instance_slots[i];
    CHECK(slot < pose.matrices.size());
    instances_[i].object_to_world = pose.matrices[slot];
  }
  u.evaluate_ms = ms_since(start);
  u.hidden = update_top_level(context_, geometry_, instances_, *build_);
  u.top_gpu_ms = build_->top_gpu_ms;
  u.top_wall_ms = build_->top_host_ms;
  return u;
}

}  // namespace vkrt
