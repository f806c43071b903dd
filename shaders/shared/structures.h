// The acceleration structures other than the BVH (docs/structures.md): the
// nodes of a regular grid, an octree, a k-d tree and a k-d tree with ropes,
// which their trace kernels (trace.comp with ACCEL_NONE, ACCEL_GRID,
// ACCEL_OCTREE, ACCEL_KDTREE, ACCEL_KDROPES) read; TracePush
// (trace_push.h) carries their box, cell size and resolution. Every structure's triangles are a GpuTriangle array
// in reference order (a triangle in several cells or leaves is stored once
// per reference), so a cell or leaf is a range [first, first + count).
// Layout: std430.
#ifndef VKRT_STRUCTURES_H
#define VKRT_STRUCTURES_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

// --- Regular grid: cells in x-fastest order --------------------------------
// Cell (i, j, k) is [lo + (i, j, k) * cell_size, lo + (i + 1, j + 1, k + 1) *
// cell_size], each product and sum rounded once (GLSL `precise`), so the
// host's cell membership and the kernel's 3D-DDA see the same planes.
struct GridCell {
  uint first;  // its references: triangles [first, first + count)
  uint count;
};
// Most cells a grid may have (8 bytes each: 128 MiB).
VKRT_CONST(uint, GRID_MAX_CELLS, 16777216u);

// --- Octree: 8 children in consecutive nodes --------------------------------
// word: OCT_INTERNAL | index of the first child (child i has x in bit 0, y in
// bit 1, z in bit 2: bit set = upper half); or a leaf's reference count.
// value: a leaf's first reference. A child's box halves its parent's at the
// centre (lo + hi) * 0.5, rounded as the host rounds it.
VKRT_CONST(uint, OCT_INTERNAL, 0x80000000u);
VKRT_CONST(uint, OCTREE_MAX_DEPTH, 16u);  // root = depth 1
struct OctNode {
  uint word;
  uint value;
};

// --- k-d tree: nodes in depth-first order ----------------------------------
// word bits 0-1: the split axis (0, 1, 2), or KD_LEAF; bits 2-31: an inner
// node's upper child (its lower child is the next node), a leaf's reference
// count. value: an inner node's split position (float bits), a leaf's first
// reference. The lower child holds the triangles with lo < split or lying
// in the plane (lo == hi == split), the upper child those with hi > split.
VKRT_CONST(uint, KD_LEAF, 3u);
VKRT_CONST(uint, KD_MAX_DEPTH, 64u);  // root = depth 1; also the traversal stack size
struct KdNode {
  uint word;
  uint value;
};

// --- k-d tree with ropes (Popov et al. 2007), 64 bytes a node ---------------
// node: as KdNode (word, value). A leaf also has its box (lo, hi) and six
// ropes, one per face (x-, x+, y-, y+, z-, z+): the index of the smallest
// node whose cell holds the whole face on the other side, or KD_ROPE_NONE
// where the face is on the scene's box.
VKRT_CONST(uint, KD_ROPE_NONE, 0xFFFFFFFFu);
struct KdRopeNode {
  vec4 lo;      // xyz: a leaf's box
  vec4 hi;
  uvec4 node;   // x = word, y = value (as KdNode), z, w: ropes z-, z+
  uvec4 ropes;  // x-, x+, y-, y+
};

VKRT_NAMESPACE_END
#endif
