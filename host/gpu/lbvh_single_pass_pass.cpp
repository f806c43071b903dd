#include "bvh_node.h"
#include "gpu/lbvh_passes.hpp"
#include "lbvh_single_pass.spv.h"

namespace vkrt {

SinglePassLbvhPass::SinglePassLbvhPass(Context& context)
    : pipeline_(context, lbvh_single_pass_spv, 7, sizeof(gpu::LbvhPush)) {}

void SinglePassLbvhPass::record(VkCommandBuffer cmd, const Buffer& sorted_keys, const Buffer& input_triangles,
                                const Buffer& sorted_prims, const Buffer& nodes, const Buffer& parents,
                                const Buffer& far_ends, const Buffer& leaf_triangles, uint32_t count,
                                uint32_t morton_bits, std::vector<DescriptorSet>& sets) {
  vkCmdFillBuffer(cmd, far_ends.get(), 0, VK_WHOLE_SIZE, gpu::BVH_EMPTY);
  compute_barrier(cmd);
  gpu::LbvhPush push{count, morton_bits, 0, 0};
  sets.push_back(pipeline_.bind(
      {&sorted_keys, &input_triangles, &sorted_prims, &nodes, &parents, &far_ends, &leaf_triangles}));
  pipeline_.dispatch(cmd, sets.back(), &push, count, gpu::LBVH_WORKGROUP_SIZE);
}

}  // namespace vkrt
