#version 460
#extension GL_GOOGLE_include_directive : require
// LBVH pass 2: Morton codes of triangle box centres, normalised to the
// centroid bounds, and the identity value array for the sort.
// 30-bit codes are stored as one uint per key; 63-bit codes as two uints
// (lo, hi), i.e. little-endian uint64. x takes the highest bit of each triple.
// Two kernels (kernels.cmake): lbvh_morton, and lbvh_morton_address with LBVH_DEVICE_ADDRESSES.
#define LBVH_INPUT_BINDING 3
#include "lbvh_arrays.glsl"

layout(local_size_x = LBVH_WORKGROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Bounds { LbvhBounds bounds; };
layout(std430, binding = 1) writeonly buffer Keys { uint keys[]; };
layout(std430, binding = 2) writeonly buffer Values { uint values[]; };

#include "common.glsl"

// Spreads the low 10 bits of v to every third bit (bit b -> bit 3b).
uint spread10(uint v) {
  v &= 0x3FFu;
  v = (v * 0x00010001u) & 0xFF0000FFu;
  v = (v * 0x00000101u) & 0x0F00F00Fu;
  v = (v * 0x00000011u) & 0xC30C30C3u;
  v = (v * 0x00000005u) & 0x49249249u;
  return v;
}

// Spreads 21 bits to every third bit of a 64-bit value (lo, hi).
uvec2 spread21(uint v) {
  uint a = spread10(v);                                          // bits 0..9  -> 0..27
  uint b = spread10(v >> 10) | (((v >> 20) & 1u) << 30);         // bits 10..20 -> 30..60
  return uvec2(a | (b << 30), b >> 2);
}

uvec2 shift_left64(uvec2 v, uint s) {
  return s == 0u ? v : uvec2(v.x << s, (v.y << s) | (v.x >> (32u - s)));
}

// clamp((c - lo) * scale, 0, 2^bits - 1), truncated; clamping before the
// conversion keeps an upper-bound centroid in its axis (HARD_CASES.md).
uint quantize(float c, float lo, float scale, uint bits) {
  float q = (c - lo) * scale;
  return uint(min(max(q, 0.0), float((1u << bits) - 1u)));
}

void main() {
  uint id = linear_invocation_id();
  if (id >= push.count) return;
  GpuTriangle t = input_triangles[id];
  vec3 c = (min(t.v0.xyz, min(t.v1.xyz, t.v2.xyz)) + max(t.v0.xyz, max(t.v1.xyz, t.v2.xyz))) * 0.5;
  uint bits = push.morton_bits / 3u;
  uvec3 q;
  for (int a = 0; a < 3; ++a) q[a] = quantize(c[a], bounds.centroid_lo[a], bounds.scale[a], bits);
  if (push.morton_bits == 30u) {
    keys[id] = (spread10(q.x) << 2) | (spread10(q.y) << 1) | spread10(q.z);
  } else {
    uvec2 k = shift_left64(spread21(q.x), 2u) | shift_left64(spread21(q.y), 1u) | spread21(q.z);
    keys[2u * id] = k.x;
    keys[2u * id + 1u] = k.y;
  }
  values[id] = id;
}
