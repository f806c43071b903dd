#include "gpu/bvh_sah_pass.hpp"

#include <cmath>

#include "bvh/metrics.hpp"
#include "bvh_sah.h"
#include "check.hpp"
#include "vk/gpu_timer.hpp"

namespace vkrt {

BvhSahPass::BvhSahPass(Context& context)
    : context_(context), pipeline_(context, Kernel::bvh_sah, 2, sizeof(gpu::BvhSahPush)), timer_(context, 1) {}

BvhSahCost BvhSahPass::cost(const GpuAccel& bvh) {
  CHECK_MSG(bvh.accel == Accel::Bvh2 && !bvh.two_level(), "the GPU SAH cost: one binary BVH");
  BvhSahCost out;
  if (bvh.node_count == 0) return out;
  const uint64_t per = gpu::BVH_SAH_NODES_PER_INVOCATION;
  const uint32_t partials = uint32_t((uint64_t(bvh.node_count) + per - 1) / per);
  const VkDeviceSize bytes = VkDeviceSize(partials + 1) * sizeof(gpu::BvhSahPartial);
  if (partials_.size() < bytes) {
    partials_ = Buffer(context_, bytes, STORAGE_USAGE, MemoryKind::HostVisible);
    context_.name_object(uint64_t(partials_.get()), VK_OBJECT_TYPE_BUFFER, "bvh sah partials");
  }
  const DescriptorSet set = pipeline_.bind({&bvh.nodes, &partials_});
  const gpu::BvhSahPush push{bvh.node_count, partials, 0, 0};
  context_.submit_and_wait([&](VkCommandBuffer cmd) {
    compute_barrier(cmd);  // whatever wrote the nodes before (a build, a refit, an upload)
    timer_.reset(cmd);
    pipeline_.dispatch(cmd, set, &push, partials, gpu::BVH_SAH_WORKGROUP_SIZE);
    timer_.mark(cmd, "bvh sah");
    host_read_barrier(cmd);
  });
  out.gpu_ms = timer_.total_ms();
  const auto* p = static_cast<const gpu::BvhSahPartial*>(partials_.mapped());
  double internal_area = 0, leaf_area_prims = 0, internal_count = 0, leaf_prims = 0;
  for (uint32_t g = 0; g < partials; ++g) {
    internal_area += p[g].internal_area;
    leaf_area_prims += p[g].leaf_area_prims;
    internal_count += p[g].internal_count;
    leaf_prims += p[g].leaf_prims;
  }
  const double root_area = p[partials].internal_area;
  const bool root_pair = p[partials].leaf_area_prims != 0.0f;
  out.cost = root_pair ? SAH_TRAVERSAL_COST : 0.0;
  if (root_area > 0)
    out.cost += (SAH_TRAVERSAL_COST * internal_area + SAH_INTERSECTION_COST * leaf_area_prims) / root_area;
  else
    out.cost += SAH_TRAVERSAL_COST * internal_count + SAH_INTERSECTION_COST * leaf_prims;
  // Beyond float's range (boxes about 1e18 wide, whose areas or their sums
  // overflow; a scene under 1e-15 wide, whose areas near float's smallest
  // normal numbers lose their precision or vanish): the tree read back and
  // walked in double, as compute_metrics defines the cost.
  const double root_extent = p[partials].internal_count;
  if (!std::isfinite(out.cost) || (root_extent > 0 && root_extent < 1e-15)) {
    out.cost = compute_metrics(download_bvh(context_, bvh)).sah_cost;
    out.host_fallback = true;
  }
  return out;
}

}  // namespace vkrt
