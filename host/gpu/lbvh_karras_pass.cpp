#include "gpu/lbvh_passes.hpp"

namespace vkrt {

KarrasPass::KarrasPass(Context& context)
    : pipeline_(context, Kernel::lbvh_karras, Kernel::lbvh_karras_address, 2, 1, LBVH_PREFER_ADDRESSES.karras) {}

void KarrasPass::record(VkCommandBuffer cmd, const Buffer& sorted_keys, const Buffer& nodes, const Buffer& parents,
                        uint32_t count, uint32_t morton_bits, std::vector<DescriptorSet>& sets) {
  LbvhLargeArrays large;
  large.nodes = &nodes;
  pipeline_.dispatch(cmd, sets, {&sorted_keys, &parents}, large, count, morton_bits, count > 1 ? count - 1 : count,
                     gpu::LBVH_WORKGROUP_SIZE);
}

}  // namespace vkrt
