#include "gpu/lbvh_passes.hpp"
#include "lbvh_karras.spv.h"

namespace vkrt {

KarrasPass::KarrasPass(Context& context) : pipeline_(context, lbvh_karras_spv, 3, sizeof(gpu::LbvhPush)) {}

void KarrasPass::record(VkCommandBuffer cmd, const Buffer& sorted_keys, const Buffer& nodes, const Buffer& parents,
                        uint32_t count, uint32_t morton_bits, std::vector<DescriptorSet>& sets) {
  gpu::LbvhPush push{count, morton_bits, 0, 0};
  sets.push_back(pipeline_.bind({&sorted_keys, &nodes, &parents}));
  pipeline_.dispatch(cmd, sets.back(), &push, count > 1 ? count - 1 : count, gpu::LBVH_WORKGROUP_SIZE);
}

}  // namespace vkrt
