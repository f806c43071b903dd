#version 460
#extension GL_GOOGLE_include_directive : require
// The level-order refit (gpu/level_refit.hpp): a binary BVH's boxes
// recomputed for moved triangles, its topology kept, one dispatch per
// height (leaves' parents first, the root last), one invocation per node
// of the level: each child's box is its leaf triangles' box, or the union
// of its node's two child boxes, written by an earlier dispatch. No
// atomics and no coherent memory (the bottom-up pass's, lbvh_fit_boxes);
// min and max are exact, so the boxes equal that pass's bit for bit.
#include "bvh_node.h"
#include "deform.h"
#include "triangle.h"

layout(local_size_x = POSE_WORKGROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Levels { uint level_nodes[]; };
layout(std430, binding = 1) buffer Nodes { BvhNode nodes[]; };
layout(std430, binding = 2) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(push_constant) uniform Push { RefitLevelPush push; };

#include "common.glsl"  // after local_size_x: linear_invocation_id() reads gl_WorkGroupSize

void child_box(ChildBox c, out vec3 lo, out vec3 hi) {
  lo = vec3(uintBitsToFloat(0x7F7FFFFFu));
  hi = -lo;
  if (c.count > 0u) {
    for (uint i = c.ref; i < c.ref + c.count; ++i) {
      GpuTriangle t = triangles[i];
      lo = min(lo, min(t.v0.xyz, min(t.v1.xyz, t.v2.xyz)));
      hi = max(hi, max(t.v0.xyz, max(t.v1.xyz, t.v2.xyz)));
    }
  } else if (c.ref != BVH_EMPTY) {
    lo = min(nodes[c.ref].child[0].lo, nodes[c.ref].child[1].lo);
    hi = max(nodes[c.ref].child[0].hi, nodes[c.ref].child[1].hi);
  }
}

void main() {
  uint i = linear_invocation_id();
  if (i >= push.count) return;
  uint node = level_nodes[push.first + i];
  for (uint slot = 0u; slot < 2u; ++slot) {
    ChildBox c = nodes[node].child[slot];
    if (c.count == 0u && c.ref == BVH_EMPTY) continue;
    vec3 lo, hi;
    child_box(c, lo, hi);
    nodes[node].child[slot].lo = lo;
    nodes[node].child[slot].hi = hi;
  }
}
