#version 460
// The trace kernel: a batch of rays through one acceleration structure,
// closest hit or any hit (TRACE_FLAG_ANY_HIT), one invocation per ray
// (trace_push.h). The structure is the kernel table's ACCEL_* define
// (accel_nodes.glsl, traverse_accel.glsl); BVH_DEVICE_ADDRESSES reads its
// nodes and triangles through device addresses; TRACE_PACKETS (bvh2) walks
// the binary BVH in subgroup packets (traverse_packet.glsl). The same
// kernel serves vkrt trace, vkrt bench and the wavefront renderer's
// closest-hit and shadow stages: rays[ray_base + i] in, hits[i] out, and
// with TRACE_FLAG_HIT_INFO the hit's triangle slot and counters.
// TRACE_TWO_LEVEL (bvh2, bvh4, bvh8): the two-level structure, instances
// over bottom-level BVHs of that layout (traverse_two_level.glsl).
#extension GL_GOOGLE_include_directive : require
#include "accel_nodes.glsl"  // first: BVH_WIDTH decides wide_node.h's WideNode
#include "trace_push.h"
#include "bvh_node.h"
#include "triangle.h"
#include "ray.h"
#include "wide_node.h"
#include "shading.h"
#include "material.h"

layout(local_size_x = TRACE_WORKGROUP_SIZE) in;
layout(push_constant, std430) uniform Push { TracePush push; };
layout(constant_id = TRACE_SPEC_ALPHA_TEST) const bool ALPHA_TEST = false;
layout(constant_id = TRACE_SPEC_TRACK_DEPTH) const bool TRACK_HIT_DEPTH = false;

#define BVH_NODES_ADDRESS push.nodes_address
#define BVH_TRIANGLES_ADDRESS push.triangles_address
#define BVH_NODES_BINDING TRACE_BINDING_NODES
#define BVH_TRIANGLES_BINDING TRACE_BINDING_TRIANGLES
#include "bvh_buffers.glsl"
layout(std430, binding = TRACE_BINDING_RAYS) readonly buffer Rays { Ray rays[]; };
layout(std430, binding = TRACE_BINDING_HITS) writeonly buffer Hits { Hit hits[]; };
layout(std430, binding = TRACE_BINDING_STATS) buffer Stats { TraceStats stats; };
layout(std430, binding = TRACE_BINDING_HIT_INFO) writeonly buffer HitInfos { TraceHitInfo hit_info[]; };
layout(std430, binding = TRACE_BINDING_QUEUE_COUNTS) readonly buffer QueueCounts { uint queue_counts[]; };
layout(std430, binding = TRACE_BINDING_RAY_SEEDS) readonly buffer RaySeeds { uint ray_seeds[]; };
layout(std430, binding = TRACE_BINDING_MATERIAL_IDS) readonly buffer MaterialIds { uint material_ids[]; };
layout(std430, binding = TRACE_BINDING_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = TRACE_BINDING_TEXCOORDS) readonly buffer Texcoords { vec4 texcoords[]; };
layout(std430, binding = TRACE_BINDING_COLORS) readonly buffer Colors { vec4 colors[]; };
layout(std430, binding = TRACE_BINDING_TEXTURES) readonly buffer Textures { GpuTexture textures[]; };
layout(std430, binding = TRACE_BINDING_TEXELS) readonly buffer Texels { uint texels[]; };
#ifdef TRACE_TWO_LEVEL
#include "instance.h"
layout(std430, binding = TRACE_BINDING_INSTANCE_NODES) readonly buffer InstanceNodes { BvhNode instance_nodes[]; };
layout(std430, binding = TRACE_BINDING_INSTANCE_BOXES) readonly buffer InstanceBoxes { GpuTriangle instance_boxes[]; };
layout(std430, binding = TRACE_BINDING_INSTANCES) readonly buffer Instances { GpuInstance instances[]; };
#endif

#define HAS_TEXTURES ((push.flags & TRACE_FLAG_ALPHA_TEXTURES) != 0u)
#define HAS_COLORS ((push.flags & TRACE_FLAG_ALPHA_COLORS) != 0u)
#define TRAVERSE_ALPHA_TEST ALPHA_TEST
#define TRAVERSE_TRACK_DEPTH TRACK_HIT_DEPTH
#define STRUCTURE_TRIANGLE_COUNT push.triangle_count
#define STRUCTURE_LO push.lo.xyz
#define STRUCTURE_HI push.hi.xyz
#define GRID_LO push.lo.xyz
#define GRID_HI push.hi.xyz
#define GRID_CELL_SIZE push.cell_size.xyz
#define GRID_RES push.res.xyz

#include "common.glsl"
#include "traverse_accel.glsl"
#ifdef TRACE_TWO_LEVEL
#include "traverse_two_level.glsl"
#endif
#include "alpha_test.glsl"
#include "stats.glsl"

void main() {
  uint id = linear_invocation_id();
  uint count = push.ray_count;
  if ((push.flags & TRACE_FLAG_QUEUE) != 0u) count = min(queue_counts[push.count_index], count);
  bool in_range = id < count;
  bool any_hit = (push.flags & TRACE_FLAG_ANY_HIT) != 0u;
  TraversalResult r = empty_traversal_result();
#ifdef TRAVERSE_PACKETS  // every lane takes part, in uniform control flow
  Ray ray = Ray(vec4(0.0), vec4(0.0));
  if (in_range) ray = rays[push.ray_base + id];
  r = traverse_packet(ray, push.node_count, any_hit, in_range);
#elif defined(TRACE_TWO_LEVEL)
  if (in_range)
    r = traverse_two_level(rays[push.ray_base + id], push.instance_node_count, any_hit,
                           ALPHA_TEST ? ray_seeds[push.ray_base + id] : 0u);
#else
  if (in_range) r = traverse(rays[push.ray_base + id], push.node_count, any_hit, ALPHA_TEST ? ray_seeds[push.ray_base + id] : 0u);
#endif
  if (in_range) {
    hits[id] = r.hit;
    if ((push.flags & TRACE_FLAG_HIT_INFO) != 0u)
      hit_info[id] = TraceHitInfo(r.leaf_slot, r.nodes_visited, r.tris_tested, r.hit_depth, r.instance);
  }
  record_traversal_stats(r, in_range);
}
