#include "gpu/refit_pass.hpp"

#include <chrono>

#include "check.hpp"
#include "vk/gpu_timer.hpp"

namespace vkrt {

RefitPass::RefitPass(Context& context) : context_(context), fit_(context) {}

RefitTiming RefitPass::refit(GpuAccel& bvh, const RefitTopology& topology, const Buffer& input) {
  CHECK_MSG(bvh.accel == Accel::Bvh2, "refit: binary BVHs only (encode the wide layouts after refitting)");
  CHECK_MSG(input.size() == uint64_t(bvh.triangle_count) * sizeof(gpu::GpuTriangle),
            "refit: the moved triangles must be as many as the tree's");
  RefitTiming timing;
  if (bvh.triangle_count == 0) return timing;
  GpuTimer timer(context_, 2);
  std::vector<DescriptorSet> sets;
  auto start = std::chrono::steady_clock::now();
  context_.submit_and_wait([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    fit_.record(cmd, input, topology.prim_ids, topology.parents, bvh.nodes, topology.counters, bvh.triangles,
                bvh.triangle_count, sets);
    timer.mark(cmd, "refit");
    compute_barrier(cmd);
  });
  timing.host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  timing.gpu_ms = timer.total_ms();
  return timing;
}

}  // namespace vkrt
