// The SAH cost of a binary BVH computed on the device (shaders/bvh_sah.comp,
// shaders/shared/bvh_sah.h): what a deforming scene's per-frame rebuild rule
// reads (gpu/deforming_accel.hpp), without reading the tree back. The cost
// is compute_metrics' (bvh/metrics.cpp):
//   C_t [root is a pair] + (C_t sum_internal A(c) + C_i sum_leaves A(c) |c|) / A(root),
// every ratio 1 where A(root) is 0. It counts every node of
// [0, node_count) once, which is the tree's walk for the GPU builders'
// trees (every node reachable from one parent); a CPU builder's tree is
// the same where it has no unreachable nodes.
//
// Error: areas are computed in float (about 4 roundings each), each
// invocation adds its 32 nodes' terms in float (at most 63 more, positive
// terms), the partials are added in double, so the cost is within about
// (4 + 64) u = 4e-6 of its value relative (u = 2^-24);
// tests/test_pose_pass.cpp checks 1e-5 against compute_metrics'
// double-precision walk. Where float's range does not hold the areas
// (boxes about 1e18 wide, or a scene under 1e-15 wide), the tree is
// read back and walked on the host instead (BvhSahCost::host_fallback).
#pragma once
#include "gpu/gpu_accel.hpp"
#include "vk/compute_pipeline.hpp"
#include "vk/gpu_timer.hpp"

namespace vkrt {

struct BvhSahCost {
  double cost = 0;    // 0 for an empty tree
  double gpu_ms = 0;  // the kernel (timestamps)
  bool host_fallback = false;  // float's range exceeded: the tree was read back and walked on the host
};

class BvhSahPass {
 public:
  explicit BvhSahPass(Context& context);
  BvhSahCost cost(const GpuAccel& bvh);  // a binary, one-level BVH
  const ComputePipeline& pipeline() const { return pipeline_; }

 private:
  Context& context_;
  ComputePipeline pipeline_;
  Buffer partials_;  // host-visible, kept between calls (grown as needed)
  GpuTimer timer_;
};

}  // namespace vkrt
