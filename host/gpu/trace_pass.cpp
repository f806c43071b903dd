#include "gpu/trace_pass.hpp"

#include "check.hpp"
#include "trace.spv.h"
#include "trace_wide4.spv.h"
#include "trace_wide8.spv.h"
#include "trace_address.spv.h"
#include "trace_address_wide4.spv.h"
#include "trace_address_wide8.spv.h"
#include "trace_packet.spv.h"
#include "trace_address_packet.spv.h"
#include "vk/gpu_timer.hpp"

namespace vkrt {

std::string access_name(TraceAccess access) { return access == TraceAccess::Addresses ? "addresses" : "bindings"; }

std::string kernel_name(TraceKernel kernel) { return kernel == TraceKernel::Packet ? "packet" : "ray"; }

TraceKernel parse_kernel(const std::string& name) {
  if (name == "ray") return TraceKernel::PerRay;
  if (name == "packet") return TraceKernel::Packet;
  throw Error("--kernel: unknown '" + name + "' (known: ray, packet)");
}

TraceAccess default_access(const Context& context) {
  return context.device_addresses_enabled() ? TraceAccess::Addresses : TraceAccess::Bindings;
}

TraceAccess parse_access(const std::string& name, const Context& context) {
  if (name == "auto") return default_access(context);
  if (name == "bindings") return TraceAccess::Bindings;
  if (name == "addresses") {
    if (!context.device_addresses_enabled())
      throw Error("--access addresses: " + context.info().name + " has no bufferDeviceAddress (use bindings)");
    return TraceAccess::Addresses;
  }
  throw Error("--access: unknown '" + name + "' (known: auto, bindings, addresses)");
}

uint64_t nodes_visited(const TraceStats& stats) {
  return (uint64_t(stats.nodes_visited_hi) << 32) | stats.nodes_visited_lo;
}

uint64_t tris_tested(const TraceStats& stats) { return (uint64_t(stats.tris_tested_hi) << 32) | stats.tris_tested_lo; }

double TraceResult::nodes_per_ray() const { return hits.empty() ? 0 : double(nodes_visited(stats)) / hits.size(); }

double TraceResult::tris_per_ray() const { return hits.empty() ? 0 : double(tris_tested(stats)) / hits.size(); }

TracePass::TracePass(Context& context, IntersectTests tests) : context_(context), tests_(tests) {}
TracePass::~TracePass() = default;

ComputePipeline& TracePass::pipeline(BvhLayout layout, TraceAccess access, TraceKernel kernel) {
  const auto constants = tests_.constants();
  if (kernel == TraceKernel::Packet) {
    if (layout != BvhLayout::Bvh2) throw Error("the packet kernel traces the bvh2 layout only, not " + layout_name(layout));
    if (!context_.info().subgroup_vote)
      throw Error("the packet kernel needs subgroup vote operations, which " + context_.info().name + " lacks");
    std::unique_ptr<ComputePipeline>& p = packet_pipelines_[size_t(access)];
    if (!p)
      p = std::make_unique<ComputePipeline>(context_, access == TraceAccess::Addresses
                                                          ? std::span<const uint32_t>(trace_address_packet_spv)
                                                          : std::span<const uint32_t>(trace_packet_spv),
                                            5, sizeof(gpu::TracePush), constants);
    return *p;
  }
  // SPIR-V by [BvhLayout][TraceAccess].
  static const std::span<const uint32_t> spirv[3][2] = {{trace_spv, trace_address_spv},
                                                        {trace_wide4_spv, trace_address_wide4_spv},
                                                        {trace_wide8_spv, trace_address_wide8_spv}};
  std::unique_ptr<ComputePipeline>& p = pipelines_[size_t(layout)][size_t(access)];
  if (!p)
    p = std::make_unique<ComputePipeline>(context_, spirv[size_t(layout)][size_t(access)], 5, sizeof(gpu::TracePush),
                                          constants);
  return *p;
}

void TracePass::record(VkCommandBuffer cmd, const GpuBvh& bvh, const Buffer& rays, const Buffer& hits,
                       const Buffer& stats, uint32_t ray_count, bool any_hit, TraceAccess access,
                       TraceKernel kernel) {
  if (access == TraceAccess::Addresses && !context_.device_addresses_enabled())
    throw Error("trace through device addresses: the device has no bufferDeviceAddress");
  sets_.clear();
  ComputePipeline& p = pipeline(bvh.layout, access, kernel);
  // Through addresses the node and triangle bindings are unused: a
  // placeholder takes them (the BVH may exceed maxStorageBufferRange).
  const bool addressed = access == TraceAccess::Addresses;
  const Buffer& nodes = addressed ? placeholder_buffer(context_) : bvh.nodes;
  const Buffer& triangles = addressed ? placeholder_buffer(context_) : bvh.triangles;
  sets_.push_back(p.bind({&nodes, &triangles, &rays, &hits, &stats}));
  gpu::TracePush push{ray_count, bvh.node_count, any_hit ? gpu::TRACE_FLAG_ANY_HIT : 0u, 0u, glm::uvec2(0), glm::uvec2(0)};
  if (access == TraceAccess::Addresses) {
    push.nodes_address = bvh.nodes.address_words();
    push.triangles_address = bvh.triangles.address_words();
  }
  p.dispatch(cmd, sets_.back(), &push, ray_count, gpu::TRACE_WORKGROUP_SIZE);
}

TraceResult run_trace(Context& context, std::span<const Ray> rays, const RecordTrace& record) {
  TraceResult result;
  if (rays.empty()) return result;
  Buffer ray_buffer = make_storage_buffer(context, rays);
  Buffer hit_buffer(context, rays.size() * sizeof(Hit), STORAGE_USAGE, MemoryKind::DeviceLocal);
  Buffer stats_buffer(context, sizeof(TraceStats), STORAGE_USAGE, MemoryKind::DeviceLocal);
  GpuTimer timer(context, 1);
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    vkCmdFillBuffer(cmd, stats_buffer.get(), 0, VK_WHOLE_SIZE, 0);
    compute_barrier(cmd);
    timer.reset(cmd);
    record(cmd, ray_buffer, hit_buffer, stats_buffer);
    timer.mark(cmd, "trace");
  });
  result.gpu_ms = timer.total_ms();
  result.hits = download<Hit>(context, hit_buffer, rays.size());
  result.stats = download<TraceStats>(context, stats_buffer, 1)[0];
  return result;
}

TraceResult TracePass::trace(const GpuBvh& bvh, std::span<const Ray> rays, bool any_hit, TraceAccess access,
                             TraceKernel kernel) {
  return run_trace(context_, rays, [&](VkCommandBuffer cmd, const Buffer& r, const Buffer& h, const Buffer& st) {
    record(cmd, bvh, r, h, st, uint32_t(rays.size()), any_hit, access, kernel);
  });
}

}  // namespace vkrt
