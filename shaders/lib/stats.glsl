// Accumulates per-ray traversal counters into `stats` (TraceStats): summed
// over the subgroup first, then one atomic per subgroup; 64-bit sums are kept
// as lo/hi uint pairs (carry on wrap-around). Call from uniform control flow.
#ifndef VKRT_STATS_GLSL
#define VKRT_STATS_GLSL
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "atomic_add64.glsl"

void record_traversal_stats(TraversalResult r, bool in_range) {
  uint overflows = subgroupAdd(in_range && r.stack_overflow ? 1u : 0u);
  uint node_sum = subgroupAdd(in_range ? r.nodes_visited : 0u);
  uint tri_sum = subgroupAdd(in_range ? r.tris_tested : 0u);
  if (subgroupElect()) {
    if (overflows != 0u) atomicAdd(stats.stack_overflows, overflows);
    ADD64(stats.nodes_visited_lo, stats.nodes_visited_hi, node_sum);
    ADD64(stats.tris_tested_lo, stats.tris_tested_hi, tri_sum);
  }
}

#endif
