#version 460
// GPU grid build, pass 2b: one workgroup scans the block totals in place
// (exclusive) and writes the grand total to sums[block_count].
#extension GL_GOOGLE_include_directive : require
#include "grid_build.glsl"
layout(local_size_x = GRID_SCAN_BLOCK) in;

shared uint s[GRID_SCAN_BLOCK];
shared uint carry;

void main() {
  uint lane = gl_LocalInvocationID.x;
  if (lane == 0u) carry = 0u;
  barrier();
  for (uint base = 0u; base < push.block_count; base += GRID_SCAN_BLOCK) {
    uint i = base + lane;
    uint v = i < push.block_count ? sums[i] : 0u;
    s[lane] = v;
    barrier();
    for (uint offset = 1u; offset < GRID_SCAN_BLOCK; offset <<= 1) {
      uint add = lane >= offset ? s[lane - offset] : 0u;
      barrier();
      s[lane] += add;
      barrier();
    }
    if (i < push.block_count) sums[i] = carry + s[lane] - v;
    barrier();
    if (lane == GRID_SCAN_BLOCK - 1u) carry += s[lane];
    barrier();
  }
  if (lane == 0u) sums[push.block_count] = carry;
}
