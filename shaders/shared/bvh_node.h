// BVH node layout shared by every builder (CPU and GPU) and by the traversal.
//
// A binary node stores the boxes of both of its children (Aila & Laine 2009),
// so one node fetch (64 bytes) lets the traversal test both children and
// visit the nearer one first. Node 0 is the root's pair of children.
//
// Child reference (ChildBox.ref, ChildBox.count):
//   count == 0, ref != BVH_EMPTY : internal child, ref = index of its node
//   count >  0                   : leaf, triangles [ref, ref + count) of the
//                                  BVH-ordered triangle array
//   count == 0, ref == BVH_EMPTY : no child (only in a root with 1 triangle)
// Layout: std430, 16-byte pieces.
#ifndef VKRT_BVH_NODE_H
#define VKRT_BVH_NODE_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, BVH_EMPTY, 0xFFFFFFFFu);
// Traversal stack entries; every builder keeps depth below this by construction.
VKRT_CONST(uint, TRAVERSAL_STACK_SIZE, 128u);
// Deepest tree a builder may produce (root = depth 1). Checked by the validator.
VKRT_CONST(uint, BVH_MAX_DEPTH, 127u);

struct ChildBox {
  vec3 lo;
  uint ref;
  vec3 hi;
  uint count;
};

struct BvhNode {
  ChildBox child[2];
};

VKRT_NAMESPACE_END
#endif
