// The trace pass over a structure other than the BVH (trace_none.comp,
// trace_grid.comp, trace_octree.comp, trace_kdtree.comp,
// trace_kdropes.comp, and their *_address variants): one invocation per
// ray, closest hit or any hit, the same rays, hits and counters as
// trace_main.glsl. The including shader defines one of STRUCTURE_NONE,
// STRUCTURE_GRID, STRUCTURE_OCTREE, STRUCTURE_KDTREE, STRUCTURE_KDROPES;
// BVH_DEVICE_ADDRESSES reads nodes and triangles through device addresses.
#include "trace_push.h"
#include "structures.h"
#include "triangle.h"
#include "ray.h"

layout(local_size_x = TRACE_WORKGROUP_SIZE) in;

layout(push_constant, std430) uniform Push { StructurePush push; };
#include "structure_nodes.glsl"
#define BVH_NODES_ADDRESS push.nodes_address
#define BVH_TRIANGLES_ADDRESS push.triangles_address
#define BVH_NODES_BINDING TRACE_BINDING_NODES
#define BVH_TRIANGLES_BINDING TRACE_BINDING_TRIANGLES
#include "bvh_buffers.glsl"
layout(std430, binding = TRACE_BINDING_RAYS) readonly buffer Rays { Ray rays[]; };
layout(std430, binding = TRACE_BINDING_HITS) writeonly buffer Hits { Hit hits[]; };
layout(std430, binding = TRACE_BINDING_STATS) buffer Stats { TraceStats stats; };

#define STRUCTURE_TRIANGLE_COUNT push.triangle_count
#define STRUCTURE_LO push.lo.xyz
#define STRUCTURE_HI push.hi.xyz
#define GRID_LO push.lo.xyz
#define GRID_HI push.hi.xyz
#define GRID_CELL_SIZE push.cell_size.xyz
#define GRID_RES push.res.xyz

#include "common.glsl"
#include "structure_traverse.glsl"
#include "stats.glsl"

void main() {
  uint id = linear_invocation_id();
  bool in_range = id < push.ray_count;
  bool any_hit = (push.flags & TRACE_FLAG_ANY_HIT) != 0u;
  TraversalResult r = empty_traversal_result();
  if (in_range) {
    r = traverse(rays[id], push.node_count, any_hit, 0u);
    hits[id] = r.hit;
  }
  record_traversal_stats(r, in_range);
}
