// The trace pass (trace*.comp): a batch of rays through the BVH, closest
// hit or any hit with TRACE_FLAG_ANY_HIT, one invocation per ray. BVH_WIDTH
// (4 or 8), when defined, selects the wide layout (wide_node.h,
// traverse_wide.glsl); else the binary one, per ray (traverse.glsl) or with
// TRACE_PACKETS in subgroup packets (traverse_packet.glsl).
// BVH_DEVICE_ADDRESSES reads nodes and triangles through device addresses.
#include "trace_push.h"
#include "bvh_node.h"
#include "triangle.h"
#include "ray.h"
#include "wide_node.h"

layout(local_size_x = TRACE_WORKGROUP_SIZE) in;

layout(push_constant, std430) uniform Push { TracePush push; };
#define BVH_NODES_ADDRESS push.nodes_address
#define BVH_TRIANGLES_ADDRESS push.triangles_address
#define BVH_NODES_BINDING TRACE_BINDING_NODES
#define BVH_TRIANGLES_BINDING TRACE_BINDING_TRIANGLES
#include "bvh_buffers.glsl"
layout(std430, binding = TRACE_BINDING_RAYS) readonly buffer Rays { Ray rays[]; };
layout(std430, binding = TRACE_BINDING_HITS) writeonly buffer Hits { Hit hits[]; };
layout(std430, binding = TRACE_BINDING_STATS) buffer Stats { TraceStats stats; };

#include "common.glsl"
#if defined(TRACE_PACKETS)
#include "traverse_packet.glsl"
#elif defined(BVH_WIDTH)
#include "traverse_wide.glsl"
#else
#include "traverse.glsl"
#endif
#include "stats.glsl"

void main() {
  uint id = linear_invocation_id();
  bool in_range = id < push.ray_count;
  bool any_hit = (push.flags & TRACE_FLAG_ANY_HIT) != 0u;
  TraversalResult r;
#ifdef TRACE_PACKETS  // every lane takes part, in uniform control flow
  Ray ray = Ray(vec4(0.0), vec4(0.0));
  if (in_range) ray = rays[id];
  r = traverse_packet(ray, push.node_count, any_hit, in_range);
  if (in_range) hits[id] = r.hit;
#else
  if (in_range) {
    r = traverse(rays[id], push.node_count, any_hit);
    hits[id] = r.hit;
  }
#endif
  record_traversal_stats(r, in_range);
}
