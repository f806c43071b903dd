#version 460
#extension GL_GOOGLE_include_directive : require
// LBVH pass 1a: bounds of all triangle boxes and of their centres. Each
// invocation reduces LBVH_BOUNDS_ITEMS triangles (strided by the dispatch
// width, so neighbouring invocations read neighbouring triangles), then the
// subgroup reduces, and one invocation per subgroup combines the result
// with atomicMin/atomicMax on order-preserving uint encodings: exact and
// independent of the order (min/max need no rounding). No shared memory and
// no barrier, which lavapipe runs slowly.
// Two kernels (kernels.cmake): lbvh_bounds (the triangles bound) and
// lbvh_bounds_address (through their device address, LBVH_DEVICE_ADDRESSES).
#extension GL_KHR_shader_subgroup_arithmetic : require
#define LBVH_INPUT_BINDING 1
#include "lbvh_arrays.glsl"

layout(local_size_x = LBVH_WORKGROUP_SIZE) in;
layout(std430, binding = 0) buffer Bounds { LbvhBounds bounds; };

#include "common.glsl"
#include "lbvh_common.glsl"

void main() {
  uint width = gl_NumWorkGroups.x * gl_NumWorkGroups.y * LBVH_WORKGROUP_SIZE;
  vec3 lo = vec3(uintBitsToFloat(0x7F7FFFFFu)), hi = -lo, clo = lo, chi = hi;  // +-FLT_MAX
  for (uint i = 0u, id = linear_invocation_id(); i < LBVH_BOUNDS_ITEMS; ++i, id += width) {
    if (id >= push.count) break;
    GpuTriangle t = input_triangles[id];
    vec3 bl = min(t.v0.xyz, min(t.v1.xyz, t.v2.xyz));
    vec3 bh = max(t.v0.xyz, max(t.v1.xyz, t.v2.xyz));
    vec3 c = (bl + bh) * 0.5;
    lo = min(lo, bl);
    hi = max(hi, bh);
    clo = min(clo, c);
    chi = max(chi, c);
  }
  lo = subgroupMin(lo); clo = subgroupMin(clo);
  hi = subgroupMax(hi); chi = subgroupMax(chi);
  if (subgroupElect()) {
    for (int a = 0; a < 3; ++a) {
      atomicMin(bounds.lo_bits[a], float_to_ordered(lo[a]));
      atomicMin(bounds.centroid_lo_bits[a], float_to_ordered(clo[a]));
      atomicMax(bounds.hi_bits[a], float_to_ordered(hi[a]));
      atomicMax(bounds.centroid_hi_bits[a], float_to_ordered(chi[a]));
    }
  }
}
