// The GPU LBVH passes, one class and one shader each (shaders/lbvh_*.comp,
// compiled with the large arrays bound and through device addresses:
// LbvhPipeline). Each records its dispatch into the caller's command
// buffer; the caller keeps the returned descriptor sets alive until the
// submission finished.
#pragma once
#include <cstdint>
#include <vector>

#include "lbvh.h"
#include "gpu/lbvh_pipeline.hpp"
#include "vk/compute_pipeline.hpp"

namespace vkrt {

// Per pass, whether its large arrays are read by address even where they
// fit a binding: the faster way on lavapipe (2 cores, 2026-12-15, medians of
// 6 alternating runs; address time / binding time): bounds 0.56-0.80,
// morton 0.77-0.99, karras 1.04, fit_boxes 1.01, single_pass 1.16, hploc
// 0.95 (docs/bvh.md). Past maxStorageBufferRange every pass uses addresses.
struct LbvhAddressPreference {
  bool bounds, morton, karras, fit_boxes, single_pass, hploc, collapse;
};
inline constexpr LbvhAddressPreference LBVH_PREFER_ADDRESSES{.bounds = true,
                                                             .morton = true,
                                                             .karras = false,
                                                             .fit_boxes = false,
                                                             .single_pass = false,
                                                             .hploc = true,
                                                             .collapse = true};

// Bounds of triangle boxes and centres, and the quantisation scale.
class LbvhBoundsPass {
 public:
  explicit LbvhBoundsPass(Context& context);
  // `bounds` (one LbvhBounds) is initialised here with vkCmdUpdateBuffer.
  void record(VkCommandBuffer cmd, const Buffer& triangles, const Buffer& bounds, uint32_t count,
              uint32_t morton_bits, std::vector<DescriptorSet>& sets);

  const LbvhPipeline& reduce() const { return reduce_; }
  const ComputePipeline& finalize() const { return finalize_; }

 private:
  LbvhPipeline reduce_;
  ComputePipeline finalize_;
};

// Morton codes (30-bit: one uint per key; 63-bit: two uints) and identity values.
class MortonPass {
 public:
  explicit MortonPass(Context& context);
  void record(VkCommandBuffer cmd, const Buffer& triangles, const Buffer& bounds, const Buffer& keys,
              const Buffer& values, uint32_t count, uint32_t morton_bits, std::vector<DescriptorSet>& sets);

  const LbvhPipeline& pipeline() const { return pipeline_; }

 private:
  LbvhPipeline pipeline_;
};

// Karras hierarchy: node children and parent pointers from the sorted keys.
class KarrasPass {
 public:
  explicit KarrasPass(Context& context);
  void record(VkCommandBuffer cmd, const Buffer& sorted_keys, const Buffer& nodes, const Buffer& parents,
              uint32_t count, uint32_t morton_bits, std::vector<DescriptorSet>& sets);

  const LbvhPipeline& pipeline() const { return pipeline_; }

 private:
  LbvhPipeline pipeline_;
};

// Bottom-up boxes and the leaf-ordered triangle array.
class FitBoxesPass {
 public:
  explicit FitBoxesPass(Context& context);
  // `counters` (one uint per node) is zeroed here.
  void record(VkCommandBuffer cmd, const Buffer& input_triangles, const Buffer& sorted_prims,
              const Buffer& parents, const Buffer& nodes, const Buffer& counters, const Buffer& leaf_triangles,
              uint32_t count, std::vector<DescriptorSet>& sets);

  const LbvhPipeline& pipeline() const { return pipeline_; }

 private:
  LbvhPipeline pipeline_;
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

  const LbvhPipeline& pipeline() const { return pipeline_; }

 private:
  LbvhPipeline pipeline_;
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

  const LbvhPipeline& pipeline() const { return pipeline_; }

 private:
  LbvhPipeline pipeline_;
};

// Leaf collapse (shaders/lbvh_collapse.comp) of a tree of one triangle
// per leaf: subtrees of at most max_leaf triangles become leaves where the
// SAH says so, the triangles laid out depth first, the kept nodes in
// preorder into `out_nodes`; their count is collapse_nodes[0].result.y.
class LeafCollapsePass {
 public:
  explicit LeafCollapsePass(Context& context);
  // `counters` (n - 1 uints) is zeroed here; collapse_nodes holds n - 1
  // LbvhCollapseNode; out_nodes n - 1 nodes, out_triangles n. n >= 2.
  void record(VkCommandBuffer cmd, const Buffer& nodes, const Buffer& leaf_triangles, const Buffer& parents,
              const Buffer& counters, const Buffer& collapse_nodes, const Buffer& out_nodes,
              const Buffer& out_triangles, uint32_t count, uint32_t max_leaf, std::vector<DescriptorSet>& sets);

  const LbvhPipeline& pipeline() const { return pipeline_; }

 private:
  LbvhPipeline pipeline_;
};

}  // namespace vkrt
