// Layouts and constants of the GPU LBVH builder passes (host/gpu/lbvh_*.cpp,
// shaders/lbvh_*.comp). std430 throughout.
//
// Pass order, recorded into one command buffer:
//   bounds (reduce + finalize) -> morton -> radix sort -> karras -> fit boxes
#ifndef VKRT_LBVH_H
#define VKRT_LBVH_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, LBVH_WORKGROUP_SIZE, 256u);
VKRT_CONST(uint, LBVH_BOUNDS_ITEMS, 16u);  // triangles per invocation of the bounds pass

// Scene and centroid bounds as order-preserving uint encodings of floats
// (see float_to_ordered in lbvh_common.glsl), so that a reduction is a set
// of atomicMin/atomicMax; finalize decodes them and computes the exact
// quantisation scale per axis.
struct LbvhBounds {
  uvec4 lo_bits;           // xyz: triangle box min (encoded)
  uvec4 hi_bits;           // xyz: triangle box max (encoded)
  uvec4 centroid_lo_bits;  // xyz: centroid box min (encoded)
  uvec4 centroid_hi_bits;  // xyz: centroid box max (encoded)
  vec4 centroid_lo;        // xyz: decoded centroid min (finalize)
  vec4 scale;              // xyz: 2^bits / extent, correctly rounded; 0 on a flat axis
};

struct LbvhPush {
  uint count;       // triangles
  uint morton_bits; // 30 or 63
  uint arg0;        // per pass: the leaf collapse's phase (0, 1, 2); else 0
  uint arg1;        // per pass: the leaf collapse's largest leaf; else 0
};

// The same, with the device addresses (uvec2: lo, hi words) of the large
// arrays for the passes' LBVH_DEVICE_ADDRESSES variants (lib/lbvh_arrays.glsl);
// an address a pass does not use is 0.
struct LbvhAddressPush {
  uint count;
  uint morton_bits;
  uint arg0;
  uint arg1;
  uvec2 input_triangles_address;
  uvec2 nodes_address;
  uvec2 leaf_triangles_address;
  uvec2 splits_address;
  uvec2 clusters_address;
  uvec2 collapse_nodes_address;
  uvec2 out_nodes_address;
  uvec2 pad;
};

// The leaf collapse's record per internal node (shaders/lbvh_collapse.comp):
// (size, kept, cost bits) of each child's subtree as its walker leaves it,
// the node's own (size, kept, cost bits, collapsed), and where it goes
// (first triangle in depth-first order, preorder index, hidden: inside a
// collapsed subtree).
struct LbvhCollapseNode {
  uvec4 child0;
  uvec4 child1;
  uvec4 result;
  uvec4 place;
};

VKRT_NAMESPACE_END
#endif
