#include "bvh_node.h"
#include "gpu/lbvh_passes.hpp"

namespace vkrt {

SinglePassLbvhPass::SinglePassLbvhPass(Context& context)
    : pipeline_(context, Kernel::lbvh_single_pass, Kernel::lbvh_single_pass_address, 4, 3, LBVH_PREFER_ADDRESSES.single_pass) {}

void SinglePassLbvhPass::record(VkCommandBuffer cmd, const Buffer& sorted_keys, const Buffer& input_triangles,
                                const Buffer& sorted_prims, const Buffer& nodes, const Buffer& parents,
                                const Buffer& far_ends, const Buffer& leaf_triangles, uint32_t count,
                                uint32_t morton_bits, std::vector<DescriptorSet>& sets) {
  vkCmdFillBuffer(cmd, far_ends.get(), 0, VK_WHOLE_SIZE, gpu::BVH_EMPTY);
  compute_barrier(cmd);
  LbvhLargeArrays large;
  large.input_triangles = &input_triangles;
  large.nodes = &nodes;
  large.leaf_triangles = &leaf_triangles;
  pipeline_.dispatch(cmd, sets, {&sorted_keys, &sorted_prims, &parents, &far_ends}, large, count, morton_bits, count,
                     gpu::LBVH_WORKGROUP_SIZE);
}

}  // namespace vkrt
