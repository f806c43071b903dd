#version 460
#extension GL_GOOGLE_include_directive : require
// LBVH pass 5: bottom-up boxes. One invocation per leaf (sorted position k)
// gathers its triangle into leaf order, writes the triangle's box into its
// parent's child slot, and walks up: an atomic counter per internal node
// lets only the second child to arrive compute the node's box and go on.
// Publication: each box write is followed by memoryBarrierBuffer() before
// the counter atomic (release), and the second arrival issues
// memoryBarrierBuffer() after it (acquire) before reading its sibling's box,
// on a coherent buffer (HARD_CASES.md: the classic race of this pass).
// Two kernels (kernels.cmake): lbvh_fit_boxes, and lbvh_fit_boxes_address with LBVH_DEVICE_ADDRESSES.
#define LBVH_INPUT_BINDING 3
#define LBVH_NODES_BINDING 4
#define LBVH_NODES_QUALIFIER coherent
#define LBVH_LEAF_TRIANGLES_BINDING 5
#include "lbvh_arrays.glsl"

layout(local_size_x = LBVH_WORKGROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Values { uint sorted_prims[]; };
layout(std430, binding = 1) readonly buffer Parents { uint parents[]; };
layout(std430, binding = 2) coherent buffer Counters { uint counters[]; };

#include "common.glsl"

void main() {
  uint n = push.count;
  uint k = linear_invocation_id();
  if (k >= n) return;

  GpuTriangle t = input_triangles[sorted_prims[k]];
  leaf_triangles[k] = t;
  vec3 lo = min(t.v0.xyz, min(t.v1.xyz, t.v2.xyz));
  vec3 hi = max(t.v0.xyz, max(t.v1.xyz, t.v2.xyz));

  uint link = parents[n - 1u + k];  // (parent << 1) | slot
  while (true) {
    uint parent = link >> 1, slot = link & 1u;
    nodes[parent].child[slot].lo = lo;
    nodes[parent].child[slot].hi = hi;
    memoryBarrierBuffer();                                  // release the box
    if (atomicAdd(counters[parent], 1u) == 0u) return;      // first arrival: the sibling goes on
    memoryBarrierBuffer();                                  // acquire the sibling's box
    lo = min(lo, nodes[parent].child[1u - slot].lo);
    hi = max(hi, nodes[parent].child[1u - slot].hi);
    if (parent == 0u) return;  // the root's box is the union of node 0's children
    link = parents[parent];
  }
}
