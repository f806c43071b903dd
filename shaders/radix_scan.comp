#version 460
// Scan step of the radix sort (reduce-then-scan, Merrill & Grimshaw 2011):
// one workgroup per row (pass, digit) of the digit-major histogram table
// hist[pass][digit][tile] replaces the row by its exclusive scan over tiles
// and writes the row's total to totals[pass][digit]. The scatter pass adds
// the exclusive scan of totals over digits, so offset[digit][tile] is global.
#extension GL_GOOGLE_include_directive : require
#include "radix_sort.h"
#include "radix_common.glsl"

layout(local_size_x = RADIX_SCAN_WG) in;

layout(std430, binding = 0) buffer Scratch { uint scratch[]; };
layout(push_constant, std430) uniform Push { RadixPush push; };

shared uint s_sum[RADIX_SCAN_WG];

void main() {
  uint row = gl_WorkGroupID.x;  // pass * RADIX_BUCKETS + digit
  uint t = gl_LocalInvocationIndex;
  uint base = RADIX_HIST_OFFSET + row * push.tiles;
  uint per = (push.tiles + RADIX_SCAN_WG - 1u) / RADIX_SCAN_WG;
  uint begin = min(t * per, push.tiles);
  uint end = min(begin + per, push.tiles);

  // ---- Reduce: each invocation sums a run of consecutive tiles
  uint sum = 0u;
  for (uint i = begin; i < end; ++i) sum += scratch[base + i];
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
    scratch[row] = running;  // totals[pass][digit]
  }
  radix_sync();

  // ---- Downsweep: exclusive scan of the run, in place
  uint running = s_sum[t];
  for (uint i = begin; i < end; ++i) {
    uint v = scratch[base + i];
    scratch[base + i] = running;
    running += v;
  }
}
