#version 460
// Scan step of one radix sort pass (reduce-then-scan, Merrill & Grimshaw
// 2011): one invocation per digit replaces row hist[digit][*] by its
// exclusive scan over tiles and writes the row's total to totals[digit].
// radix_scatter adds the exclusive scan of totals over digits, so that
// offset[digit][tile] is global. Rows are short (n / RADIX_TILE entries) and
// a serial scan needs no barrier: on lavapipe, no coroutine either.
#extension GL_GOOGLE_include_directive : require
#include "radix_common.glsl"

layout(local_size_x = RADIX_SCAN_WG) in;

layout(std430, binding = 0) buffer Scratch { uint scratch[]; };

void main() {
  uvec2 diff_bits = uvec2(scratch[RADIX_DIFF_BITS_OFFSET], scratch[RADIX_DIFF_BITS_OFFSET + 1u]);
  if (radix_pass_is_constant(diff_bits, push.pass)) return;  // radix_scatter copies
  uint digit = gl_GlobalInvocationID.x;                      // dispatched exactly RADIX_BUCKETS
  uint row = RADIX_HIST_OFFSET + digit * push.tiles;
  uint running = 0u;
  for (uint i = 0u; i < push.tiles; ++i) {
    uint v = scratch[row + i];
    scratch[row + i] = running;
    running += v;
  }
  scratch[RADIX_TOTALS_OFFSET + digit] = running;
}
