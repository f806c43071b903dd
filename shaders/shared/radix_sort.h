// Constants, bindings and push constants of the LSD radix sort
// (radix_hist*.comp, radix_scan.comp, radix_scatter*.comp). std430.
//
// Keys are 32-bit (uint[]) or 64-bit stored as uvec2 {lo, hi} (the
// little-endian layout of a uint64_t array); values are 32-bit.
//
// The scratch buffer holds, as uints:
//   [0, RADIX_MAX_PASSES * RADIX_BUCKETS)         totals[pass][digit]
//   [RADIX_HIST_OFFSET, + passes * RADIX_BUCKETS * tiles)
//                                                  hist[pass][digit][tile]
// hist is digit-major so that after radix_scan, totals' exclusive scan plus
// hist[pass][digit][tile] is where the tile's keys of that digit go.
#ifndef VKRT_RADIX_SORT_H
#define VKRT_RADIX_SORT_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, RADIX_DIGIT_BITS, 8u);
VKRT_CONST(uint, RADIX_BUCKETS, 256u);       // 1 << RADIX_DIGIT_BITS
VKRT_CONST(uint, RADIX_MAX_PASSES, 8u);      // 64-bit keys
VKRT_CONST(uint, RADIX_HIST_OFFSET, 2048u);  // RADIX_MAX_PASSES * RADIX_BUCKETS

// One tile = the keys one scatter workgroup ranks: RADIX_SCATTER_WG
// invocations, each owning RADIX_ITEMS consecutive keys. Its per-invocation
// digit counters (16 bits, two digits per uint) take
// RADIX_BUCKETS / 2 * RADIX_SCATTER_WG * 4 bytes of shared memory (16 KiB).
VKRT_CONST(uint, RADIX_SCATTER_WG, 32u);
VKRT_CONST(uint, RADIX_ITEMS, 128u);
VKRT_CONST(uint, RADIX_TILE, 4096u);  // RADIX_SCATTER_WG * RADIX_ITEMS, < 65536
VKRT_CONST(uint, RADIX_HIST_WG, 64u);
VKRT_CONST(uint, RADIX_SCAN_WG, 64u);

VKRT_CONST(uint, RADIX_BINDING_SRC_KEYS, 0u);
VKRT_CONST(uint, RADIX_BINDING_SRC_VALUES, 1u);
VKRT_CONST(uint, RADIX_BINDING_DST_KEYS, 2u);
VKRT_CONST(uint, RADIX_BINDING_DST_VALUES, 3u);
VKRT_CONST(uint, RADIX_BINDING_SCRATCH, 4u);
// radix_hist*: keys at 0, scratch at 1. radix_scan: scratch at 0.
VKRT_CONST(uint, RADIX_HIST_BINDING_KEYS, 0u);
VKRT_CONST(uint, RADIX_HIST_BINDING_SCRATCH, 1u);

// One push block for every radix pipeline.
struct RadixPush {
  uint n;         // number of pairs (> 0)
  uint tiles;     // ceil(n / RADIX_TILE)
  uint key_bits;  // low bits that take part, 1..64; higher bits are ignored
  uint pass;      // radix_scatter: which digit (bits [8 pass, 8 pass + 8))
};

VKRT_NAMESPACE_END
#endif
