// What plays an animated scene's structure, frame by frame (the viewer,
// docs/viewer.md "Animations"): DeformingAccel (gpu/deforming_accel.hpp:
// one level, the vertices posed on the GPU and the tree refitted or
// rebuilt) or RigidInstancesAccel (gpu/rigid_instances.hpp: two levels
// whose animation moves instances only, the top level rebuilt). Each
// update reports what it did as a FrameUpdate, the same fields for both.
#pragma once
#include <cstdint>

#include "gpu/gpu_accel.hpp"

namespace vkrt {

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
  // Two levels (RigidInstancesAccel): the top level's build over the
  // instances' new boxes (GPU), the whole step's wall time (boxes, uploads,
  // the build's submit and wait, the copies into the built buffers), and
  // the instances not drawn at this pose (instance_problem: scaled to 0).
  double top_gpu_ms = 0;
  double top_wall_ms = 0;
  uint32_t hidden = 0;
  double gpu_ms() const { return pose_gpu_ms + refit_gpu_ms + sah_gpu_ms + rebuild_gpu_ms + top_gpu_ms; }
};

class AnimatedAccel {
 public:
  virtual ~AnimatedAccel() = default;
  // Poses the scene at `time` (seconds) and updates the structure.
  virtual FrameUpdate update(double time) = 0;
  // What the renderer traces; its buffers stay the same across updates
  // unless an update says it rebuilt (FrameUpdate::rebuilt).
  virtual const GpuAccel& accel() const = 0;
  virtual uint32_t rebuilds() const = 0;
  // The update's own kernels compiled ahead (lavapipe: once per cache), and the time.
  virtual uint32_t kernels_compiled() const = 0;
  virtual double compile_ms() const = 0;
};

}  // namespace vkrt
