// The SAH cost of a binary BVH on the device (bvh_sah.comp,
// gpu/bvh_sah_pass.hpp): the per-frame rebuild rule of a deforming scene
// reads one number instead of the whole tree.
//
// Each invocation sums the terms of BVH_SAH_NODES_PER_INVOCATION nodes
// (nodes i, i + T, i + 2T, ... for T invocations, so that neighbouring
// invocations read neighbouring nodes) in float, in a fixed order, and
// writes one BvhSahPartial; the host adds the partials in double. No
// shared memory or barriers (a workgroup reduction's 8 barriers made the
// pass about 3x slower on lavapipe). The terms are not yet divided by the
// root's area, so that the host can take the metrics' rule for a root of
// area 0 (bvh/metrics.cpp: every ratio 1). Layout: std430.
#ifndef VKRT_BVH_SAH_H
#define VKRT_BVH_SAH_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, BVH_SAH_WORKGROUP_SIZE, 64u);
VKRT_CONST(uint, BVH_SAH_NODES_PER_INVOCATION, 32u);

// partials[i] for invocation i < partial_count; partials[partial_count] holds the
// root: x = the area of the union of node 0's children, y = 1 when node 0
// has a second child (the root is a node, not a single leaf), z = that
// union's largest extent, w = 0.
struct BvhSahPartial {
  float internal_area;   // sum of the areas of internal children
  float leaf_area_prims; // sum over leaf children of area x triangles
  float internal_count;  // internal children
  float leaf_prims;      // triangles in leaf children
};

struct BvhSahPush {
  uint node_count;
  uint partial_count;  // T: invocations, ceil(node_count / BVH_SAH_NODES_PER_INVOCATION)
  uint pad0;
  uint pad1;
};

VKRT_NAMESPACE_END
#endif
