// Push constants, bindings and counters of the trace kernels (trace.comp,
// one per acceleration structure and access: shaders/kernels.cmake), the
// only traversal code there is: vkrt trace and vkrt bench run them on ray
// files, the wavefront renderer on its ray queues. std430.
//
// Records: rays in, hits out (ray.h; the on-disk format of vkrt trace).
// The renderer asks for a superset with TRACE_FLAG_HIT_INFO: per ray also
// a TraceHitInfo (the hit triangle's slot in the structure's triangle
// array, which shading reads, and the ray's traversal counters, which the
// heat views show).
#ifndef VKRT_TRACE_PUSH_H
#define VKRT_TRACE_PUSH_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, TRACE_BINDING_NODES, 0u);      // the structure's nodes (cells) through a binding
VKRT_CONST(uint, TRACE_BINDING_TRIANGLES, 1u);  // its triangles in leaf (reference) order, primitive id in v0.w
VKRT_CONST(uint, TRACE_BINDING_RAYS, 2u);       // Ray[]: ray i is rays[ray_base + i]
VKRT_CONST(uint, TRACE_BINDING_HITS, 3u);       // Hit[]: hits[i]
VKRT_CONST(uint, TRACE_BINDING_STATS, 4u);      // TraceStats (the start of RenderStats too)
VKRT_CONST(uint, TRACE_BINDING_HIT_INFO, 5u);   // TraceHitInfo[] (TRACE_FLAG_HIT_INFO)
VKRT_CONST(uint, TRACE_BINDING_QUEUE_COUNTS, 6u);  // uint[] (TRACE_FLAG_QUEUE: the ray count)
VKRT_CONST(uint, TRACE_BINDING_RAY_SEEDS, 7u);  // uint[]: ray i's alpha seed is ray_seeds[ray_base + i] (alpha test)
// The alpha test's material data (render_push.h's buffers of the same names).
VKRT_CONST(uint, TRACE_BINDING_MATERIAL_IDS, 8u);
VKRT_CONST(uint, TRACE_BINDING_MATERIALS, 9u);
VKRT_CONST(uint, TRACE_BINDING_TEXCOORDS, 10u);
VKRT_CONST(uint, TRACE_BINDING_COLORS, 11u);
VKRT_CONST(uint, TRACE_BINDING_TEXTURES, 12u);
VKRT_CONST(uint, TRACE_BINDING_TEXELS, 13u);
// The two-level structure's top level (gpu/two_level_accel.hpp): its
// binary nodes over the instances, its leaves' instance boxes (in leaf
// order, instance id in v0.w) and the instances (instance.h). The nodes
// and triangles bindings above hold the bottom levels.
VKRT_CONST(uint, TRACE_BINDING_INSTANCE_NODES, 14u);
VKRT_CONST(uint, TRACE_BINDING_INSTANCE_BOXES, 15u);
VKRT_CONST(uint, TRACE_BINDING_INSTANCES, 16u);
VKRT_CONST(uint, TRACE_BINDINGS, 17u);
VKRT_CONST(uint, TRACE_WORKGROUP_SIZE, 64u);

VKRT_CONST(uint, TRACE_FLAG_ANY_HIT, 1u);    // stop at the first hit in [tmin, tmax] (shadow rays)
VKRT_CONST(uint, TRACE_FLAG_QUEUE, 2u);      // the ray count is queue_counts[count_index], at most ray_count
VKRT_CONST(uint, TRACE_FLAG_HIT_INFO, 4u);   // also write hit_info[i]
VKRT_CONST(uint, TRACE_FLAG_ALPHA_TEXTURES, 8u);  // alpha test: the scene has textures (base colour alpha)
VKRT_CONST(uint, TRACE_FLAG_ALPHA_COLORS, 16u);   // alpha test: the scene has COLOR_0

// Specialization constants (besides intersect_tests.h's): the alpha test
// of masked and blended materials, the one place a trace kernel reads a
// texture (alpha_test.glsl); and the BVH depth of the closest hit
// (TraceHitInfo::depth, for the bvh-depth view). Both off by default.
VKRT_CONST(uint, TRACE_SPEC_ALPHA_TEST, 0u);
VKRT_CONST(uint, TRACE_SPEC_TRACK_DEPTH, 1u);

// The ray-query trace (trace_ray_query.comp) on the driver's acceleration
// structure: the same push constants (ray_count, flags), rays and hits.
VKRT_CONST(uint, RAY_QUERY_BINDING_TLAS, 0u);
VKRT_CONST(uint, RAY_QUERY_BINDING_RAYS, 1u);
VKRT_CONST(uint, RAY_QUERY_BINDING_HITS, 2u);

// One push struct for every acceleration structure: the cell structures
// read lo..res, the BVHs ignore them.
struct TracePush {
  uint ray_count;       // rays; with TRACE_FLAG_QUEUE the most there may be
  uint node_count;      // nodes or cells; 0 for an empty scene: every ray misses
  uint flags;           // TRACE_FLAG_*
  uint triangle_count;  // triangles (references) in the triangle array (none: every one per ray)
  // The address variants (trace_*_address) read nodes and triangles
  // through these device addresses (lo, hi), not the bindings.
  uvec2 nodes_address;
  uvec2 triangles_address;
  uint ray_base;        // ray i is rays[ray_base + i] (and its seed ray_seeds[ray_base + i])
  uint count_index;     // TRACE_FLAG_QUEUE: the ray count is queue_counts[count_index]
  uint instance_node_count;  // two levels: the top level's nodes (node_count: the bottom levels')
  uint pad1;
  vec4 lo;         // cell structures: xyz the lower corner of the grid or of the root cell
  vec4 hi;         // xyz: the upper corner (grid: lo + res * cell_size)
  vec4 cell_size;  // grid: the cell size per axis
  uvec4 res;       // grid: cells per axis, w = their product
};

// Per ray, with TRACE_FLAG_HIT_INFO.
struct TraceHitInfo {
  uint slot;           // the hit triangle's index in the triangle array (0 on a miss); two levels: the bottom levels' array
  uint nodes_visited;  // nodes or cells
  uint tris_tested;
  uint depth;          // TRACE_SPEC_TRACK_DEPTH: the depth of the node whose leaf gave the hit (root = 1), else 0
  uint instance;       // two levels: the instance hit (AccelTopLevel::instances' index), else 0
};

// Counters the trace kernels accumulate with atomics. RenderStats begins
// with one, so that the renderer's trace stages count into the render's.
struct TraceStats {
  uint stack_overflows;  // rays whose stack would have overflowed (or whose rope walk stalled)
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
