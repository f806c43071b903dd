#version 460
// LBVH pass 1a: bounds of all triangle boxes and of their centres, reduced
// per subgroup, then per workgroup in shared memory, then with one atomic
// per workgroup and component on order-preserving uint encodings (exact and
// order-independent: min/max need no rounding).
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "lbvh.h"
#include "triangle.h"

layout(local_size_x = LBVH_WORKGROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = 1) buffer Bounds { LbvhBounds bounds; };
layout(push_constant, std430) uniform Push { LbvhPush push; };

#include "common.glsl"
#include "lbvh_common.glsl"

// 12 values: box lo xyz, centroid lo xyz (min); box hi xyz, centroid hi xyz (max).
shared uint partial[12][LBVH_WORKGROUP_SIZE];

void main() {
  uint id = linear_invocation_id();
  uint lane = gl_LocalInvocationID.x;
  uvec3 lo = uvec3(0xFFFFFFFFu), hi = uvec3(0u), clo = uvec3(0xFFFFFFFFu), chi = uvec3(0u);
  if (id < push.count) {
    GpuTriangle t = triangles[id];
    vec3 bl = min(t.v0.xyz, min(t.v1.xyz, t.v2.xyz));
    vec3 bh = max(t.v0.xyz, max(t.v1.xyz, t.v2.xyz));
    vec3 c = (bl + bh) * 0.5;
    for (int a = 0; a < 3; ++a) {
      lo[a] = float_to_ordered(bl[a]);
      hi[a] = float_to_ordered(bh[a]);
      clo[a] = float_to_ordered(c[a]);
      chi[a] = float_to_ordered(c[a]);
    }
  }
  // Subgroup, then workgroup reduction.
  lo = subgroupMin(lo); clo = subgroupMin(clo);
  hi = subgroupMax(hi); chi = subgroupMax(chi);
  uint sg = gl_SubgroupID;
  if (subgroupElect()) {
    for (int a = 0; a < 3; ++a) {
      partial[a][sg] = lo[a];
      partial[3 + a][sg] = clo[a];
      partial[6 + a][sg] = hi[a];
      partial[9 + a][sg] = chi[a];
    }
  }
  barrier();
  if (lane < 12u) {
    uint v = partial[lane][0];
    for (uint s = 1u; s < gl_NumSubgroups; ++s) v = lane < 6u ? min(v, partial[lane][s]) : max(v, partial[lane][s]);
    uint a = lane % 3u;
    if (lane < 3u) atomicMin(bounds.lo_bits[a], v);
    else if (lane < 6u) atomicMin(bounds.centroid_lo_bits[a], v);
    else if (lane < 9u) atomicMax(bounds.hi_bits[a], v);
    else atomicMax(bounds.centroid_hi_bits[a], v);
  }
}
