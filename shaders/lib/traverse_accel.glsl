// The one traversal entry: traverse(ray, node_count, any_hit, alpha_seed)
// of the acceleration structure accel_nodes.glsl chose. Requires the
// bindings of bvh_buffers.glsl and, for the cell structures,
// STRUCTURE_TRIANGLE_COUNT (none), STRUCTURE_LO, STRUCTURE_HI (the trees),
// GRID_LO, GRID_HI, GRID_CELL_SIZE, GRID_RES (the grid). With
// TRAVERSE_PACKETS (bvh2 only), traverse_packet() instead.
#ifndef VKRT_TRAVERSE_ACCEL_GLSL
#define VKRT_TRAVERSE_ACCEL_GLSL
#include "accel_nodes.glsl"
#if defined(ACCEL_NONE)
#include "traverse_none.glsl"
#elif defined(ACCEL_GRID)
#include "traverse_grid.glsl"
#elif defined(ACCEL_OCTREE)
#include "traverse_octree.glsl"
#elif defined(ACCEL_KDTREE)
#include "traverse_kdtree.glsl"
#elif defined(ACCEL_KDROPES)
#include "traverse_kdropes.glsl"
#elif defined(ACCEL_BVH4) || defined(ACCEL_BVH8)
#include "traverse_wide.glsl"
#elif defined(TRAVERSE_PACKETS)
#include "traverse_packet.glsl"
#else
#include "traverse.glsl"
#endif
#endif
