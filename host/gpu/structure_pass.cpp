#include "gpu/structure_pass.hpp"

#include "check.hpp"
#include "trace_grid.spv.h"
#include "trace_grid_address.spv.h"
#include "trace_kdropes.spv.h"
#include "trace_kdropes_address.spv.h"
#include "trace_kdtree.spv.h"
#include "trace_kdtree_address.spv.h"
#include "trace_none.spv.h"
#include "trace_none_address.spv.h"
#include "trace_octree.spv.h"
#include "trace_octree_address.spv.h"

namespace vkrt {

StructureTracePass::StructureTracePass(Context& context) : context_(context), bvh_pass_(context) {}
StructureTracePass::~StructureTracePass() = default;

ComputePipeline& StructureTracePass::pipeline(StructureKind kind, TraceAccess access) {
  CHECK_MSG(kind != StructureKind::Bvh, "the BVH is traced by TracePass");
  // SPIR-V by [StructureKind][TraceAccess], in the enum's order.
  static const std::span<const uint32_t> spirv[5][2] = {{trace_none_spv, trace_none_address_spv},
                                                        {trace_grid_spv, trace_grid_address_spv},
                                                        {trace_octree_spv, trace_octree_address_spv},
                                                        {trace_kdtree_spv, trace_kdtree_address_spv},
                                                        {trace_kdropes_spv, trace_kdropes_address_spv}};
  std::unique_ptr<ComputePipeline>& p = pipelines_[size_t(kind)][size_t(access)];
  if (!p)
    p = std::make_unique<ComputePipeline>(context_, spirv[size_t(kind)][size_t(access)], 5,
                                          sizeof(gpu::StructurePush));
  return *p;
}

void StructureTracePass::record(VkCommandBuffer cmd, const GpuStructure& s, const Buffer& rays, const Buffer& hits,
                                const Buffer& stats, uint32_t ray_count, bool any_hit, TraceAccess access) {
  if (access == TraceAccess::Addresses && !context_.device_addresses_enabled())
    throw Error("trace through device addresses: the device has no bufferDeviceAddress");
  sets_.clear();
  ComputePipeline& p = pipeline(s.structure, access);
  const bool addressed = access == TraceAccess::Addresses;
  // An empty buffer cannot be bound: the placeholder takes its binding.
  const Buffer& nodes = addressed || s.nodes.size() == 0 ? placeholder_buffer(context_) : s.nodes;
  const Buffer& triangles = addressed || s.triangles.size() == 0 ? placeholder_buffer(context_) : s.triangles;
  sets_.push_back(p.bind({&nodes, &triangles, &rays, &hits, &stats}));
  gpu::StructurePush push = s.structure_params;
  push.ray_count = ray_count;
  push.node_count = s.node_count;
  push.flags = any_hit ? gpu::TRACE_FLAG_ANY_HIT : 0u;
  push.triangle_count = s.triangle_count;
  push.nodes_address = glm::uvec2(0);
  push.triangles_address = glm::uvec2(0);
  if (addressed) {
    if (s.nodes.size()) push.nodes_address = s.nodes.address_words();
    if (s.triangles.size()) push.triangles_address = s.triangles.address_words();
  }
  p.dispatch(cmd, sets_.back(), &push, ray_count, gpu::TRACE_WORKGROUP_SIZE);
}

TraceResult StructureTracePass::trace(const BuiltStructure& s, std::span<const Ray> rays, bool any_hit,
                                      TraceAccess access) {
  if (s.kind == StructureKind::Bvh) return bvh_pass_.trace(s.bvh->gpu, rays, any_hit, access);
  return run_trace(context_, rays, [&](VkCommandBuffer cmd, const Buffer& r, const Buffer& h, const Buffer& st) {
    record(cmd, s.gpu, r, h, st, uint32_t(rays.size()), any_hit, access);
  });
}

}  // namespace vkrt
