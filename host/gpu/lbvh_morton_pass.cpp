#include "gpu/lbvh_passes.hpp"
#include "lbvh_morton.spv.h"

namespace vkrt {

MortonPass::MortonPass(Context& context) : pipeline_(context, lbvh_morton_spv, 4, sizeof(gpu::LbvhPush)) {}

void MortonPass::record(VkCommandBuffer cmd, const Buffer& triangles, const Buffer& bounds, const Buffer& keys,
                        const Buffer& values, uint32_t count, uint32_t morton_bits,
                        std::vector<DescriptorSet>& sets) {
  gpu::LbvhPush push{count, morton_bits, 0, 0};
  sets.push_back(pipeline_.bind({&triangles, &bounds, &keys, &values}));
  pipeline_.dispatch(cmd, sets.back(), &push, count, gpu::LBVH_WORKGROUP_SIZE);
}

}  // namespace vkrt
