#include "gpu/level_refit.hpp"

#include <algorithm>
#include <numeric>

#include "check.hpp"
#include "deform.h"
#include "vk/gpu_timer.hpp"

namespace vkrt {

RefitLevels make_refit_levels(Context& context, const GpuAccel& bvh) {
  CHECK_MSG(bvh.accel == Accel::Bvh2 && !bvh.two_level(), "refit levels: one binary BVH");
  const auto nodes = download<gpu::BvhNode>(context, bvh.nodes, bvh.node_count);
  std::vector<uint32_t> height(nodes.size(), 0), preorder;
  preorder.reserve(nodes.size());
  std::vector<uint32_t> stack = {0};
  while (!stack.empty() && !nodes.empty()) {
    const uint32_t n = stack.back();
    stack.pop_back();
    preorder.push_back(n);
    for (const gpu::ChildBox& c : nodes[n].child)
      if (c.count == 0 && c.ref != gpu::BVH_EMPTY) {
        CHECK_MSG(c.ref < nodes.size(), "refit levels: a child beyond the nodes");
        stack.push_back(c.ref);
      }
  }
  for (auto it = preorder.rbegin(); it != preorder.rend(); ++it) {  // children before their parents
    uint32_t h = 1;
    for (const gpu::ChildBox& c : nodes[*it].child)
      if (c.count == 0 && c.ref != gpu::BVH_EMPTY) h = std::max(h, height[c.ref] + 1);
    height[*it] = h;
  }
  std::vector<uint32_t> order = preorder;
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return height[a] < height[b]; });
  RefitLevels out;
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && height[order[j]] == height[order[i]]) ++j;
    out.levels.push_back({uint32_t(i), uint32_t(j - i)});
    i = j;
  }
  out.nodes_by_height = make_storage_buffer(context, std::span<const uint32_t>(order));
  return out;
}

LevelRefitPass::LevelRefitPass(Context& context)
    : context_(context),
      pipeline_(context, Kernel::refit_levels, 3, sizeof(gpu::RefitLevelPush)),
      timer_(context, 1) {}

double LevelRefitPass::refit(GpuAccel& bvh, const RefitLevels& levels) {
  if (levels.levels.empty()) return 0;
  const DescriptorSet set = pipeline_.bind({&levels.nodes_by_height, &bvh.nodes, &bvh.triangles});
  context_.submit_and_wait([&](VkCommandBuffer cmd) {
    timer_.reset(cmd);
    for (const auto& [first, count] : levels.levels) {
      const gpu::RefitLevelPush push{first, count, 0, 0};
      pipeline_.dispatch(cmd, set, &push, count, gpu::POSE_WORKGROUP_SIZE);
      compute_barrier(cmd);
    }
    timer_.mark(cmd, "refit levels");
  });
  return timer_.total_ms();
}

}  // namespace vkrt
