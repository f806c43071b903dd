#include "gpu/lbvh_passes.hpp"

namespace vkrt {

MortonPass::MortonPass(Context& context)
    : pipeline_(context, Kernel::lbvh_morton, Kernel::lbvh_morton_address, 3, 1, LBVH_PREFER_ADDRESSES.morton) {}

void MortonPass::record(VkCommandBuffer cmd, const Buffer& triangles, const Buffer& bounds, const Buffer& keys,
                        const Buffer& values, uint32_t count, uint32_t morton_bits,
                        std::vector<DescriptorSet>& sets) {
  LbvhLargeArrays large;
  large.input_triangles = &triangles;
  pipeline_.dispatch(cmd, sets, {&bounds, &keys, &values}, large, count, morton_bits, count, gpu::LBVH_WORKGROUP_SIZE);
}

}  // namespace vkrt
