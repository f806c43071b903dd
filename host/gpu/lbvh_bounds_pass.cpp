#include "gpu/lbvh_passes.hpp"

namespace vkrt {

LbvhBoundsPass::LbvhBoundsPass(Context& context)
    : reduce_(context, Kernel::lbvh_bounds, Kernel::lbvh_bounds_address, 1, 1, LBVH_PREFER_ADDRESSES.bounds),
      finalize_(context, Kernel::lbvh_bounds_finalize, 1, sizeof(gpu::LbvhPush)) {}

void LbvhBoundsPass::record(VkCommandBuffer cmd, const Buffer& triangles, const Buffer& bounds, uint32_t count,
                            uint32_t morton_bits, std::vector<DescriptorSet>& sets) {
  // Identity elements of min (all ones) and max (zero) in the ordered encoding.
  gpu::LbvhBounds init{};
  init.lo_bits = init.centroid_lo_bits = glm::uvec4(0xFFFFFFFFu);
  vkCmdUpdateBuffer(cmd, bounds.get(), 0, sizeof(init), &init);
  compute_barrier(cmd);
  LbvhLargeArrays large;
  large.input_triangles = &triangles;
  reduce_.dispatch(cmd, sets, {&bounds}, large, count, morton_bits,
                   (uint64_t(count) + gpu::LBVH_BOUNDS_ITEMS - 1) / gpu::LBVH_BOUNDS_ITEMS, gpu::LBVH_WORKGROUP_SIZE);
  compute_barrier(cmd);
  gpu::LbvhPush push{count, morton_bits, 0, 0};
  sets.push_back(finalize_.bind({&bounds}));
  finalize_.dispatch_groups(cmd, sets.back(), &push, 1);
}

}  // namespace vkrt
