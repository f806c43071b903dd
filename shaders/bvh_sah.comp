#version 460
#extension GL_GOOGLE_include_directive : require
// The SAH cost's sums over a binary BVH (shared/bvh_sah.h): invocation i of
// T sums the children's terms of nodes i, i + T, i + 2T, ... below
// node_count, every node of [0, node_count) counted once (the GPU
// builders' trees: every node is reachable, each from one parent). Areas
// in float, 2 (ex ey + ey ez + ez ex) of the child's box; the sums in a
// fixed order, so that a tree gives the same partials on every run.
#include "bvh_node.h"
#include "bvh_sah.h"

layout(local_size_x = BVH_SAH_WORKGROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Nodes { BvhNode nodes[]; };
layout(std430, binding = 1) writeonly buffer Partials { BvhSahPartial partials[]; };
layout(push_constant) uniform Push { BvhSahPush push; };

#include "common.glsl"  // after local_size_x: linear_invocation_id() reads gl_WorkGroupSize

float box_area(vec3 lo, vec3 hi) {
  vec3 e = hi - lo;
  return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
}

bool is_empty(ChildBox c) { return c.count == 0u && c.ref == BVH_EMPTY; }

void main() {
  const uint i = linear_invocation_id();
  if (i >= push.partial_count) return;
  vec4 s = vec4(0.0);
  for (uint node = i; node < push.node_count; node += push.partial_count) {
    BvhNode n = nodes[node];
    for (uint k = 0u; k < 2u; ++k) {
      ChildBox c = n.child[k];
      if (is_empty(c)) continue;
      float a = box_area(c.lo, c.hi);
      s += c.count > 0u ? vec4(0.0, a * float(c.count), 0.0, float(c.count)) : vec4(a, 0.0, 1.0, 0.0);
    }
    if (node == 0u) {
      vec3 lo = n.child[0].lo, hi = n.child[0].hi;
      bool pair = !is_empty(n.child[1]);
      if (pair) {
        lo = min(lo, n.child[1].lo);
        hi = max(hi, n.child[1].hi);
      }
      vec3 e = hi - lo;
      partials[push.partial_count] = BvhSahPartial(box_area(lo, hi), pair ? 1.0 : 0.0, max(e.x, max(e.y, e.z)), 0.0);
    }
  }
  partials[i] = BvhSahPartial(s.x, s.y, s.z, s.w);
}
