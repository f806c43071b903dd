// Upfront pass of the radix sort: the digit histogram of one tile for EVERY
// pass at once (keys are read once), written digit-major to
// hist[pass][digit][tile]. Counting order does not matter, so shared atomics
// are fine here. Reduce step of reduce-then-scan (Merrill & Grimshaw,
// "High Performance and Scalable Radix Sorting", 2011).
#include "radix_sort.h"
#include "radix_common.glsl"

layout(local_size_x = RADIX_HIST_WG) in;

layout(std430, binding = RADIX_HIST_BINDING_KEYS) readonly buffer Keys { RADIX_KEY keys[]; };
layout(std430, binding = RADIX_HIST_BINDING_SCRATCH) writeonly buffer Scratch { uint scratch[]; };
layout(push_constant, std430) uniform Push { RadixPush push; };

shared uint s_hist[RADIX_MAX_PASSES * RADIX_BUCKETS];

void main() {
  uint tile = radix_tile_id();
  if (tile >= push.tiles) return;  // whole workgroup: padding of a 2D split
  uint t = gl_LocalInvocationIndex;
  uint passes = radix_passes(push.key_bits);
  uint entries = passes * RADIX_BUCKETS;

  // ---- Clear the counters
  for (uint i = t; i < entries; i += RADIX_HIST_WG) s_hist[i] = 0u;
  radix_sync();

  // ---- Count every digit of every key of the tile
  uint begin = tile * RADIX_TILE;
  uint end = min(begin + RADIX_TILE, push.n);
  for (uint i = begin + t; i < end; i += RADIX_HIST_WG) {
    RADIX_KEY key = keys[i];
    for (uint p = 0u; p < passes; ++p)
      atomicAdd(s_hist[p * RADIX_BUCKETS + radix_digit(key, p, push.key_bits)], 1u);
  }
  radix_sync();

  // ---- Publish: row (pass, digit) of the digit-major table, column tile
  for (uint i = t; i < entries; i += RADIX_HIST_WG)
    scratch[RADIX_HIST_OFFSET + i * push.tiles + tile] = s_hist[i];
}
