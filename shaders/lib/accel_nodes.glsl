// The node type of the acceleration structure a kernel traces, chosen by
// one of ACCEL_NONE, ACCEL_GRID, ACCEL_OCTREE, ACCEL_KDTREE, ACCEL_KDROPES,
// ACCEL_BVH2, ACCEL_BVH4, ACCEL_BVH8 (the kernel table's defines), for
// bvh_buffers.glsl: BVH_NODE_TYPE and BVH_NODE_ALIGN for the cell
// structures (structures.h), BVH_WIDTH for the wide BVHs (wide_node.h);
// ACCEL_CELLS for the cell structures. Include traverse_accel.glsl after
// the bindings for its traverse().
#ifndef VKRT_ACCEL_NODES_GLSL
#define VKRT_ACCEL_NODES_GLSL
#include "structures.h"
#if defined(ACCEL_NONE) || defined(ACCEL_GRID)
#define BVH_NODE_TYPE GridCell
#define BVH_NODE_ALIGN 8
#elif defined(ACCEL_OCTREE)
#define BVH_NODE_TYPE OctNode
#define BVH_NODE_ALIGN 8
#elif defined(ACCEL_KDTREE)
#define BVH_NODE_TYPE KdNode
#define BVH_NODE_ALIGN 8
#elif defined(ACCEL_KDROPES)
#define BVH_NODE_TYPE KdRopeNode
#define BVH_NODE_ALIGN 16
#elif defined(ACCEL_BVH4)
#define BVH_WIDTH 4
#elif defined(ACCEL_BVH8)
#define BVH_WIDTH 8
#elif !defined(ACCEL_BVH2)
#error "define one of ACCEL_NONE, ACCEL_GRID, ACCEL_OCTREE, ACCEL_KDTREE, ACCEL_KDROPES, ACCEL_BVH2, ACCEL_BVH4, ACCEL_BVH8"
#endif
#if defined(ACCEL_NONE) || defined(ACCEL_GRID) || defined(ACCEL_OCTREE) || defined(ACCEL_KDTREE) || \
    defined(ACCEL_KDROPES)
#define ACCEL_CELLS
#endif
#endif
