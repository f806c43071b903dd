// The level-order refit (shaders/refit_levels.comp): a binary BVH's boxes
// recomputed for moved triangles already in its leaf order (the pose pass
// gathers them there), one dispatch per node height, leaves' parents
// first. Its boxes are RefitPass's bit for bit (min and max are exact),
// without that pass's per-node atomics and coherent memory, and without
// gathering the triangles into leaf order (the pose pass has). The order
// of the nodes by height is computed once per tree (make_refit_levels: the
// nodes read back and walked on the host).
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "gpu/gpu_accel.hpp"
#include "vk/compute_pipeline.hpp"
#include "vk/gpu_timer.hpp"

namespace vkrt {

struct RefitLevels {
  Buffer nodes_by_height;  // internal node indices, lowest height first
  std::vector<std::pair<uint32_t, uint32_t>> levels;  // (first, count) per height
};

// Heights: a node whose children are leaves has height 1; else 1 + its
// highest child's.
RefitLevels make_refit_levels(Context& context, const GpuAccel& bvh);

class LevelRefitPass {
 public:
  explicit LevelRefitPass(Context& context);
  // Rewrites bvh's node boxes from its triangles (leaf order); returns the
  // GPU time (timestamps), ms.
  double refit(GpuAccel& bvh, const RefitLevels& levels);
  const ComputePipeline& pipeline() const { return pipeline_; }

 private:
  Context& context_;
  ComputePipeline pipeline_;
  GpuTimer timer_;  // kept: refitted every frame of a playing animation
};

}  // namespace vkrt
