// The GPU encoder of the wide layouts (shaders/wide_encode4.comp,
// wide_encode8.comp): a binary BVH on the device in, a 4- or 8-wide BVH on
// the device out, one dispatch per level of the wide tree. The same
// collapse, slots and outward quantisation as the host encoder
// (bvh/wide_bvh.hpp), for binary BVHs whose leaves fit a wide node without
// cutting or grouping (the GPU builders': one triangle per leaf).
#pragma once
#include <cstdint>
#include <memory>

#include "gpu/gpu_accel.hpp"
#include "vk/compute_pipeline.hpp"

namespace vkrt {

struct WideEncodeResult {
  GpuAccel gpu;           // layout Bvh4 or Bvh8
  uint32_t depth = 0;   // levels of the wide tree (root = 1)
  double gpu_ms = 0;    // timestamps of the dispatches, summed
  double host_ms = 0;   // wall time, submits and counter reads included
};

class WideEncodePass {
 public:
  explicit WideEncodePass(Context& context);
  ~WideEncodePass();

  // Throws vkrt::Error when the binary BVH needs the host encoder's leaf
  // cutting or grouping (say which), or the tree would be too deep.
  WideEncodeResult encode(const GpuAccel& binary, uint32_t width);

 private:
  Context& context_;
  std::unique_ptr<ComputePipeline> pipelines_[2];  // 4-wide, 8-wide; made on first use
};

// A device wide BVH read back into host form (its words and the prim ids of
// its triangles), e.g. to validate it.
WideBvh download_wide_bvh(Context& context, const GpuAccel& gpu, uint32_t depth);

}  // namespace vkrt
