// Constants, bindings and push constants of the LSD radix sort
// (radix_hist*.comp, radix_scan.comp, radix_scatter*.comp). std430.
//
// Keys are 32-bit (uint[]) or 64-bit stored as uvec2 {lo, hi} (the bytes of
// a little-endian uint64_t array); values are 32-bit.
//
// A tile is RADIX_TILE consecutive pairs, ranked by one workgroup of WG
// invocations (specialization constant RADIX_SPEC_WG, 8 or 16), invocation
// t owning the RADIX_TILE / WG consecutive pairs from t * RADIX_TILE / WG.
//
// The scratch buffer holds, as uints (tiles = ceil(n / RADIX_TILE)):
//   [0, 2)                  diff bits {lo, hi}: OR over keys of key ^ key[0]
//   [RADIX_TOTALS_OFFSET, + RADIX_BUCKETS)            totals[digit] of the pass
//   [RADIX_HIST_OFFSET, + RADIX_BUCKETS * tiles)      hist[digit][tile], digit-major
//   [radix_column_offset(tiles), + tiles * RADIX_BUCKETS * WG / 2)
//        columns[tile][digit][invocation], 16 bits each (two per uint): how
//        many keys of that digit the tile's earlier invocations own
// hist and columns are rewritten by every pass.
#ifndef VKRT_RADIX_SORT_H
#define VKRT_RADIX_SORT_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, RADIX_DIGIT_BITS, 8u);
VKRT_CONST(uint, RADIX_BUCKETS, 256u);  // 1 << RADIX_DIGIT_BITS
VKRT_CONST(uint, RADIX_MAX_PASSES, 8u);  // 64-bit keys
VKRT_CONST(uint, RADIX_TILE, 4096u);     // < 65536: column counts are 16-bit
VKRT_CONST(uint, RADIX_SCAN_WG, 64u);
VKRT_CONST(uint, RADIX_SPEC_WG, 0u);     // specialization constant id of WG
VKRT_CONST(uint, RADIX_MAX_WG, 16u);     // shared memory: RADIX_BUCKETS * WG uints

VKRT_CONST(uint, RADIX_DIFF_BITS_OFFSET, 0u);
VKRT_CONST(uint, RADIX_TOTALS_OFFSET, 256u);
VKRT_CONST(uint, RADIX_HIST_OFFSET, 512u);

// radix_scatter*: pairs from SRC to DST. radix_hist*: keys at 0, scratch at 1.
// radix_scan: scratch at 0.
VKRT_CONST(uint, RADIX_BINDING_SRC_KEYS, 0u);
VKRT_CONST(uint, RADIX_BINDING_SRC_VALUES, 1u);
VKRT_CONST(uint, RADIX_BINDING_DST_KEYS, 2u);
VKRT_CONST(uint, RADIX_BINDING_DST_VALUES, 3u);
VKRT_CONST(uint, RADIX_BINDING_SCRATCH, 4u);
VKRT_CONST(uint, RADIX_HIST_BINDING_KEYS, 0u);
VKRT_CONST(uint, RADIX_HIST_BINDING_SCRATCH, 1u);

// One push block for every radix pipeline.
struct RadixPush {
  uint n;         // number of pairs (> 1)
  uint tiles;     // ceil(n / RADIX_TILE)
  uint key_bits;  // low bits that take part, 1..64; higher bits are ignored
  uint pass;      // digit: bits [8 pass, 8 pass + 8)
};

VKRT_NAMESPACE_END
#endif
