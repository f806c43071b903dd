#include "bvh_node.h"
#include "gpu/lbvh_passes.hpp"
#include "hploc.h"

namespace vkrt {

HplocPass::HplocPass(Context& context)
    : pipeline_(context, Kernel::lbvh_hploc, Kernel::lbvh_hploc_address, 4, 5, LBVH_PREFER_ADDRESSES.hploc) {}

void HplocPass::record(VkCommandBuffer cmd, const Buffer& sorted_keys, const Buffer& input_triangles,
                       const Buffer& sorted_prims, const Buffer& nodes, const Buffer& parents, const Buffer& splits,
                       const Buffer& clusters, const Buffer& leaf_triangles, const Buffer& node_counter,
                       uint32_t count, uint32_t morton_bits, std::vector<DescriptorSet>& sets) {
  vkCmdFillBuffer(cmd, splits.get(), 0, VK_WHOLE_SIZE, gpu::BVH_EMPTY);
  vkCmdFillBuffer(cmd, node_counter.get(), 0, VK_WHOLE_SIZE, 0);
  compute_barrier(cmd);
  LbvhLargeArrays large;
  large.input_triangles = &input_triangles;
  large.nodes = &nodes;
  large.leaf_triangles = &leaf_triangles;
  large.splits = &splits;
  large.clusters = &clusters;
  pipeline_.dispatch(cmd, sets, {&sorted_keys, &sorted_prims, &parents, &node_counter}, large, count, morton_bits,
                     count, gpu::HPLOC_GROUP_SIZE);
}

}  // namespace vkrt
