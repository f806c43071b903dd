#include "gpu/lbvh_passes.hpp"
#include "lbvh_fit_boxes.spv.h"

namespace vkrt {

FitBoxesPass::FitBoxesPass(Context& context) : pipeline_(context, lbvh_fit_boxes_spv, 6, sizeof(gpu::LbvhPush)) {}

void FitBoxesPass::record(VkCommandBuffer cmd, const Buffer& input_triangles, const Buffer& sorted_prims,
                          const Buffer& parents, const Buffer& nodes, const Buffer& counters,
                          const Buffer& leaf_triangles, uint32_t count, std::vector<DescriptorSet>& sets) {
  vkCmdFillBuffer(cmd, counters.get(), 0, VK_WHOLE_SIZE, 0);
  compute_barrier(cmd);
  gpu::LbvhPush push{count, 0, 0, 0};
  sets.push_back(pipeline_.bind({&input_triangles, &sorted_prims, &parents, &nodes, &counters, &leaf_triangles}));
  pipeline_.dispatch(cmd, sets.back(), &push, count, gpu::LBVH_WORKGROUP_SIZE);
}

}  // namespace vkrt
