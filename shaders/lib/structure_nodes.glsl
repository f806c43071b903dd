// The node type of the structure the including shader traces (structures.h),
// for bvh_buffers.glsl: by STRUCTURE_NONE, STRUCTURE_GRID,
// STRUCTURE_OCTREE, STRUCTURE_KDTREE or STRUCTURE_KDROPES; nothing for the
// BVH. Include structure_traverse.glsl after the bindings for its traverse().
#ifndef VKRT_STRUCTURE_NODES_GLSL
#define VKRT_STRUCTURE_NODES_GLSL
#include "structures.h"
#if defined(STRUCTURE_NONE) || defined(STRUCTURE_GRID)
#define BVH_NODE_TYPE GridCell
#define BVH_NODE_ALIGN 8
#elif defined(STRUCTURE_OCTREE)
#define BVH_NODE_TYPE OctNode
#define BVH_NODE_ALIGN 8
#elif defined(STRUCTURE_KDTREE)
#define BVH_NODE_TYPE KdNode
#define BVH_NODE_ALIGN 8
#elif defined(STRUCTURE_KDROPES)
#define BVH_NODE_TYPE KdRopeNode
#define BVH_NODE_ALIGN 16
#endif
#if defined(STRUCTURE_NONE) || defined(STRUCTURE_GRID) || defined(STRUCTURE_OCTREE) || defined(STRUCTURE_KDTREE) || \
    defined(STRUCTURE_KDROPES)
#define STRUCTURE_CELLS
#endif
#endif
