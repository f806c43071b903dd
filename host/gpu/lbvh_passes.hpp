// The GPU LBVH passes, one class and one shader each (shaders/lbvh_*.comp).
// Each records its dispatch into the caller's command buffer; the caller
// keeps the returned descriptor sets alive until the submission finished.
#pragma once
#include <cstdint>
#include <vector>

#include "lbvh.h"
#include "vk/compute_pipeline.hpp"

namespace vkrt {

// Bounds of triangle boxes and centres, and the quantisation scale.
class LbvhBoundsPass {
 public:
  explicit LbvhBoundsPass(Context& context);
  // `bounds` (one LbvhBounds) is initialised here with vkCmdUpdateBuffer.
  void record(VkCommandBuffer cmd, const Buffer& triangles, const Buffer& bounds, uint32_t count,
              uint32_t morton_bits, std::vector<DescriptorSet>& sets);

 private:
  ComputePipeline reduce_;
  ComputePipeline finalize_;
};

// Morton codes (30-bit: one uint per key; 63-bit: two uints) and identity values.
class MortonPass {
 public:
  explicit MortonPass(Context& context);
  void record(VkCommandBuffer cmd, const Buffer& triangles, const Buffer& bounds, const Buffer& keys,
              const Buffer& values, uint32_t count, uint32_t morton_bits, std::vector<DescriptorSet>& sets);

 private:
  ComputePipeline pipeline_;
};

// Karras hierarchy: node children and parent pointers from the sorted keys.
class KarrasPass {
 public:
  explicit KarrasPass(Context& context);
  void record(VkCommandBuffer cmd, const Buffer& sorted_keys, const Buffer& nodes, const Buffer& parents,
              uint32_t count, uint32_t morton_bits, std::vector<DescriptorSet>& sets);

 private:
  ComputePipeline pipeline_;
};

// Bottom-up boxes and the leaf-ordered triangle array.
class FitBoxesPass {
 public:
  explicit FitBoxesPass(Context& context);
  // `counters` (one uint per node) is zeroed here.
  void record(VkCommandBuffer cmd, const Buffer& input_triangles, const Buffer& sorted_prims,
              const Buffer& parents, const Buffer& nodes, const Buffer& counters, const Buffer& leaf_triangles,
              uint32_t count, std::vector<DescriptorSet>& sets);

 private:
  ComputePipeline pipeline_;
};

// Hierarchy and boxes in one bottom-up pass (Apetrei 2014): the nodes,
// parent links and leaf-ordered triangles of KarrasPass + FitBoxesPass, bit
// for bit, without their binary searches or second walk.
class SinglePassLbvhPass {
 public:
  explicit SinglePassLbvhPass(Context& context);
  // `far_ends` (one uint per split, n - 1) is set to BVH_EMPTY here.
  void record(VkCommandBuffer cmd, const Buffer& sorted_keys, const Buffer& input_triangles,
              const Buffer& sorted_prims, const Buffer& nodes, const Buffer& parents, const Buffer& far_ends,
              const Buffer& leaf_triangles, uint32_t count, uint32_t morton_bits, std::vector<DescriptorSet>& sets);

 private:
  ComputePipeline pipeline_;
};

// H-PLOC (shaders/lbvh_hploc.comp): the single pass's walk with PLOC
// merging of each subtree's clusters in workgroups of HPLOC_GROUP_SIZE.
class HplocPass {
 public:
  explicit HplocPass(Context& context);
  // `splits` (n - 1 HplocSplit) and `node_counter` (one uint) are reset
  // here; `clusters` holds n HplocCluster.
  void record(VkCommandBuffer cmd, const Buffer& sorted_keys, const Buffer& input_triangles,
              const Buffer& sorted_prims, const Buffer& nodes, const Buffer& parents, const Buffer& splits,
              const Buffer& clusters, const Buffer& leaf_triangles, const Buffer& node_counter, uint32_t count,
              uint32_t morton_bits, std::vector<DescriptorSet>& sets);

 private:
  ComputePipeline pipeline_;
};

}  // namespace vkrt
