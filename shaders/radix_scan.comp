#version 460
// Scan step of one radix sort pass (reduce-then-scan, Merrill & Grimshaw
// 2011): one workgroup per digit replaces row hist[digit][*] by its
// exclusive scan over tiles and writes the row's total to totals[digit].
// radix_scatter adds the exclusive scan of totals over digits, so that
// offset[digit][tile] is global.
#extension GL_GOOGLE_include_directive : require
#include "radix_common.glsl"

layout(local_size_x = RADIX_SCAN_WG) in;

layout(std430, binding = 0) buffer Scratch { uint scratch[]; };

shared uint s_sum[RADIX_SCAN_WG];

void main() {
  uvec2 diff_bits = uvec2(scratch[RADIX_DIFF_BITS_OFFSET], scratch[RADIX_DIFF_BITS_OFFSET + 1u]);
  if (radix_pass_is_constant(diff_bits, push.pass)) return;  // radix_scatter copies
  uint digit = gl_WorkGroupID.x;
  uint t = gl_LocalInvocationID.x;
  uint row = RADIX_HIST_OFFSET + digit * push.tiles;
  uint per = (push.tiles + RADIX_SCAN_WG - 1u) / RADIX_SCAN_WG;
  uint begin = min(t * per, push.tiles);
  uint end = min(begin + per, push.tiles);

  // ---- Reduce: each invocation sums a run of consecutive tiles
  uint sum = 0u;
  for (uint i = begin; i < end; ++i) sum += scratch[row + i];
  s_sum[t] = sum;
  radix_sync();

  // ---- Scan the run sums (few: one invocation does it serially)
  if (t == 0u) {
    uint running = 0u;
    for (uint i = 0u; i < RADIX_SCAN_WG; ++i) {
      uint v = s_sum[i];
      s_sum[i] = running;
      running += v;
    }
    scratch[RADIX_TOTALS_OFFSET + digit] = running;
  }
  radix_sync();

  // ---- Downsweep: exclusive scan of the run, in place
  uint running = s_sum[t];
  for (uint i = begin; i < end; ++i) {
    uint v = scratch[row + i];
    scratch[row + i] = running;
    running += v;
  }
}
