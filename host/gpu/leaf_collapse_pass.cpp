#include "check.hpp"
#include "gpu/lbvh_passes.hpp"

namespace vkrt {

LeafCollapsePass::LeafCollapsePass(Context& context)
    : pipeline_(context, Kernel::lbvh_collapse, Kernel::lbvh_collapse_address, 2, 5, LBVH_PREFER_ADDRESSES.collapse) {}

void LeafCollapsePass::record(VkCommandBuffer cmd, const Buffer& nodes, const Buffer& leaf_triangles,
                              const Buffer& parents, const Buffer& counters, const Buffer& collapse_nodes,
                              const Buffer& out_nodes, const Buffer& out_triangles, uint32_t count, uint32_t max_leaf,
                              std::vector<DescriptorSet>& sets) {
  CHECK_MSG(count >= 2, "leaf collapse: a tree of at least two triangles");
  LbvhLargeArrays large;
  large.input_triangles = &leaf_triangles;
  large.nodes = &nodes;
  large.leaf_triangles = &out_triangles;
  large.collapse_nodes = &collapse_nodes;
  large.out_nodes = &out_nodes;
  vkCmdFillBuffer(cmd, counters.get(), 0, VK_WHOLE_SIZE, 0);
  compute_barrier(cmd);
  const uint64_t invocations[3] = {count, 2ull * count - 1, count - 1ull};  // leaves; nodes and leaves; nodes
  for (uint32_t phase = 0; phase < 3; ++phase) {
    pipeline_.dispatch(cmd, sets, {&parents, &counters}, large, count, 0, invocations[phase],
                       gpu::LBVH_WORKGROUP_SIZE, phase, max_leaf);
    compute_barrier(cmd);
  }
}

}  // namespace vkrt
