#include "gpu/lbvh_passes.hpp"

namespace vkrt {

FitBoxesPass::FitBoxesPass(Context& context)
    : pipeline_(context, Kernel::lbvh_fit_boxes, Kernel::lbvh_fit_boxes_address, 3, 3, LBVH_PREFER_ADDRESSES.fit_boxes) {}

void FitBoxesPass::record(VkCommandBuffer cmd, const Buffer& input_triangles, const Buffer& sorted_prims,
                          const Buffer& parents, const Buffer& nodes, const Buffer& counters,
                          const Buffer& leaf_triangles, uint32_t count, std::vector<DescriptorSet>& sets) {
  vkCmdFillBuffer(cmd, counters.get(), 0, VK_WHOLE_SIZE, 0);
  compute_barrier(cmd);
  LbvhLargeArrays large;
  large.input_triangles = &input_triangles;
  large.nodes = &nodes;
  large.leaf_triangles = &leaf_triangles;
  pipeline_.dispatch(cmd, sets, {&sorted_prims, &parents, &counters}, large, count, 0, count, gpu::LBVH_WORKGROUP_SIZE);
}

}  // namespace vkrt
