// The trace pass (trace.comp, trace_wide4.comp, trace_wide8.comp): a batch
// of rays through the BVH, closest hit or any hit with TRACE_FLAG_ANY_HIT,
// one invocation per ray. BVH_WIDTH (4 or 8), when defined, selects the
// wide layout (wide_node.h, traverse_wide.glsl); else the binary one.
#include "trace_push.h"
#include "bvh_node.h"
#include "triangle.h"
#include "ray.h"
#include "wide_node.h"

layout(local_size_x = TRACE_WORKGROUP_SIZE) in;

#ifdef BVH_WIDTH
layout(std430, binding = TRACE_BINDING_NODES) readonly buffer Nodes { WideNode nodes[]; };
#else
layout(std430, binding = TRACE_BINDING_NODES) readonly buffer Nodes { BvhNode nodes[]; };
#endif
layout(std430, binding = TRACE_BINDING_TRIANGLES) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = TRACE_BINDING_RAYS) readonly buffer Rays { Ray rays[]; };
layout(std430, binding = TRACE_BINDING_HITS) writeonly buffer Hits { Hit hits[]; };
layout(std430, binding = TRACE_BINDING_STATS) buffer Stats { TraceStats stats; };
layout(push_constant, std430) uniform Push { TracePush push; };

#include "common.glsl"
#ifdef BVH_WIDTH
#include "traverse_wide.glsl"
#else
#include "traverse.glsl"
#endif
#include "stats.glsl"

void main() {
  uint id = linear_invocation_id();
  bool in_range = id < push.ray_count;
  TraversalResult r;
  if (in_range) {
    r = traverse(rays[id], push.node_count, (push.flags & TRACE_FLAG_ANY_HIT) != 0u);
    hits[id] = r.hit;
  }
  record_traversal_stats(r, in_range);
}
