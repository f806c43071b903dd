// Layouts and constants of the H-PLOC pass (shaders/lbvh_hploc.comp,
// host/gpu/hploc_pass.cpp; Benthin, Meister, Barczak et al., HPG 2024),
// builder `hploc`. std430.
#ifndef VKRT_HPLOC_H
#define VKRT_HPLOC_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

// The cooperating group: a workgroup of this many invocations shares one
// merge window through shared memory, whatever the device's subgroup size
// (lavapipe 8, NVIDIA 32, AMD 32/64), so every device builds the same tree.
VKRT_CONST(uint, HPLOC_GROUP_SIZE, 32u);
// A subtree of more primitives than this is merged down to this many
// clusters (half the group: two children's clusters fill one window).
VKRT_CONST(uint, HPLOC_MERGE_THRESHOLD, 16u);
// How far, in Morton order, a cluster looks for its nearest neighbour.
VKRT_CONST(uint, HPLOC_SEARCH_RADIUS, 8u);

// One cluster of a subtree: its box and its id (a sorted leaf k < n, or
// n + node index). A subtree over sorted leaves [l, r] keeps its clusters
// at positions l, l + 1, ... of the cluster array.
struct HplocCluster {
  vec3 lo;
  uint id;
  vec3 hi;
  uint pad;
};

// Per split of the sorted codes (n - 1): the walk's meeting point.
struct HplocSplit {
  uint far_end;        // BVH_EMPTY until the first child arrives (atomicExchange)
  uint left_clusters;  // cluster counts the children leave before the exchange
  uint right_clusters;
  uint pad;
};

VKRT_NAMESPACE_END
#endif
