// Push constants and bindings of the trace pass (trace.comp). std430.
#ifndef VKRT_TRACE_PUSH_H
#define VKRT_TRACE_PUSH_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, TRACE_BINDING_NODES, 0u);
VKRT_CONST(uint, TRACE_BINDING_TRIANGLES, 1u);
VKRT_CONST(uint, TRACE_BINDING_RAYS, 2u);
VKRT_CONST(uint, TRACE_BINDING_HITS, 3u);
VKRT_CONST(uint, TRACE_BINDING_STATS, 4u);
VKRT_CONST(uint, TRACE_WORKGROUP_SIZE, 64u);

VKRT_CONST(uint, TRACE_FLAG_ANY_HIT, 1u);

// The ray-query trace (trace_ray_query.comp) on the driver's acceleration
// structure: same push constants (node_count unused), rays and hits.
VKRT_CONST(uint, RAY_QUERY_BINDING_TLAS, 0u);
VKRT_CONST(uint, RAY_QUERY_BINDING_RAYS, 1u);
VKRT_CONST(uint, RAY_QUERY_BINDING_HITS, 2u);

struct TracePush {
  uint ray_count;
  uint node_count;  // 0 for an empty scene: every ray misses
  uint flags;       // TRACE_FLAG_*
  uint pad;
  // The address variants (trace_address*.comp) read the nodes and the
  // triangles through these device addresses (lo, hi), not the bindings.
  uvec2 nodes_address;
  uvec2 triangles_address;
};

// Counters the trace pass accumulates with atomics (one instance per dispatch).
struct TraceStats {
  uint stack_overflows;  // rays whose stack would have overflowed
  uint nodes_visited_lo; // sum over rays of nodes visited (64 bit, lo/hi)
  uint nodes_visited_hi;
  uint tris_tested_lo;   // sum over rays of triangles tested
  uint tris_tested_hi;
  uint pad0;
  uint pad1;
  uint pad2;
};

VKRT_NAMESPACE_END
#endif
