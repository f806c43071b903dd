// The trace pass over any acceleration structure (build_structure.hpp):
// the BVH through TracePass (its --layout and --access), the others through
// their own kernels (trace_none.comp, trace_grid.comp, trace_octree.comp,
// trace_kdtree.comp, trace_kdropes.comp, each with a device-address
// variant). The same rays, hits and counters (TraceStats: cells or nodes
// visited, triangles tested; stack_overflows also counts a rope walk that
// stalled).
#pragma once
#include <memory>
#include <span>
#include <vector>

#include "gpu/build_structure.hpp"
#include "gpu/trace_pass.hpp"

namespace vkrt {

class StructureTracePass {
 public:
  explicit StructureTracePass(Context& context);
  ~StructureTracePass();

  // Records the dispatch of a non-BVH structure; `stats` zeroed before.
  void record(VkCommandBuffer cmd, const GpuStructure& s, const Buffer& rays, const Buffer& hits, const Buffer& stats,
              uint32_t ray_count, bool any_hit, TraceAccess access);

  // Uploads the rays, traces them through `s` and reads the hits back.
  TraceResult trace(const BuiltStructure& s, std::span<const Ray> rays, bool any_hit,
                    TraceAccess access = TraceAccess::Bindings);

  TracePass& bvh_pass() { return bvh_pass_; }

 private:
  ComputePipeline& pipeline(StructureKind kind, TraceAccess access);
  Context& context_;
  TracePass bvh_pass_;
  std::unique_ptr<ComputePipeline> pipelines_[5][2];  // by StructureKind (None..KdRopes) and TraceAccess
  std::vector<DescriptorSet> sets_;
};

}  // namespace vkrt
