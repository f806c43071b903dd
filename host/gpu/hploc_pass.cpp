#include "bvh_node.h"
#include "gpu/lbvh_passes.hpp"
#include "hploc.h"
#include "lbvh_hploc.spv.h"

namespace vkrt {

HplocPass::HplocPass(Context& context) : pipeline_(context, lbvh_hploc_spv, 9, sizeof(gpu::LbvhPush)) {}

void HplocPass::record(VkCommandBuffer cmd, const Buffer& sorted_keys, const Buffer& input_triangles,
                       const Buffer& sorted_prims, const Buffer& nodes, const Buffer& parents, const Buffer& splits,
                       const Buffer& clusters, const Buffer& leaf_triangles, const Buffer& node_counter,
                       uint32_t count, uint32_t morton_bits, std::vector<DescriptorSet>& sets) {
  vkCmdFillBuffer(cmd, splits.get(), 0, VK_WHOLE_SIZE, gpu::BVH_EMPTY);
  vkCmdFillBuffer(cmd, node_counter.get(), 0, VK_WHOLE_SIZE, 0);
  compute_barrier(cmd);
  gpu::LbvhPush push{count, morton_bits, 0, 0};
  sets.push_back(pipeline_.bind({&sorted_keys, &input_triangles, &sorted_prims, &nodes, &parents, &splits, &clusters,
                                 &leaf_triangles, &node_counter}));
  pipeline_.dispatch(cmd, sets.back(), &push, count, gpu::HPLOC_GROUP_SIZE);
}

}  // namespace vkrt
