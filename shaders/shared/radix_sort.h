// Constants, bindings and push constants of the LSD radix sort
// (radix_hist.comp, radix_scan.comp, radix_scatter.comp). std430.
//
// Keys are 32-bit (uint[]) or 64-bit stored as uvec2 {lo, hi} (the bytes of
// a little-endian uint64_t array); values are 32-bit (uint[]). The sort
// reads them in pass 0 and writes them back in a final unpack; between
// passes pairs travel interleaved, key first: 32-bit keys as uint64_t
// key | value << 32 (uvec2 without shaderInt64), 64-bit keys as u64vec2
// {key, value} (uvec4 {lo, hi, value, 0}). One load and one store per pair
// instead of two, and half the write streams (lavapipe pays per component,
// and its caches per stream).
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
// totals, hist and columns are rewritten by every pass.
#ifndef VKRT_RADIX_SORT_H
#define VKRT_RADIX_SORT_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, RADIX_DIGIT_BITS, 8u);
VKRT_CONST(uint, RADIX_BUCKETS, 256u);   // 1 << RADIX_DIGIT_BITS
VKRT_CONST(uint, RADIX_MAX_PASSES, 8u);  // 64-bit keys
VKRT_CONST(uint, RADIX_TILE, 32768u);    // <= 65536: column offsets are 16-bit
VKRT_CONST(uint, RADIX_SCAN_WG, 8u);
VKRT_CONST(uint, RADIX_MAX_WG, 16u);     // shared memory: RADIX_BUCKETS * WG uints

// Specialization constant ids.
VKRT_CONST(uint, RADIX_SPEC_WG, 0u);         // invocations per tile
VKRT_CONST(uint, RADIX_SPEC_SRC_PAIRS, 1u);  // radix_scatter*: read pairs
VKRT_CONST(uint, RADIX_SPEC_DST_PAIRS, 2u);  // radix_scatter*: write pairs

VKRT_CONST(uint, RADIX_DIFF_BITS_OFFSET, 0u);
VKRT_CONST(uint, RADIX_TOTALS_OFFSET, 256u);
VKRT_CONST(uint, RADIX_HIST_OFFSET, 512u);

// radix_scatter*: SRC to DST, as separate arrays or as pairs.
VKRT_CONST(uint, RADIX_BINDING_SRC_KEYS, 0u);
VKRT_CONST(uint, RADIX_BINDING_SRC_VALUES, 1u);
VKRT_CONST(uint, RADIX_BINDING_SRC_PAIRS, 2u);
VKRT_CONST(uint, RADIX_BINDING_DST_KEYS, 3u);
VKRT_CONST(uint, RADIX_BINDING_DST_VALUES, 4u);
VKRT_CONST(uint, RADIX_BINDING_DST_PAIRS, 5u);
VKRT_CONST(uint, RADIX_BINDING_SCRATCH, 6u);
VKRT_CONST(uint, RADIX_SCATTER_BINDINGS, 7u);
// radix_hist: the keys' uints at 0, scratch at 1. radix_scan: scratch at 0.
VKRT_CONST(uint, RADIX_HIST_BINDING_WORDS, 0u);
VKRT_CONST(uint, RADIX_HIST_BINDING_SCRATCH, 1u);

VKRT_CONST(uint, RADIX_FLAG_COPY, 1u);   // radix_scatter: copy, do not permute
VKRT_CONST(uint, RADIX_FLAG_KEY64, 2u);  // radix_hist: 64-bit keys {lo, hi}

// One push block for every radix pipeline.
struct RadixPush {
  uint n;         // number of pairs (> 1)
  uint tiles;     // ceil(n / RADIX_TILE)
  uint key_bits;  // low bits that take part, 1..64; higher bits are ignored
  uint pass;      // digit: bits [8 pass, 8 pass + 8)
  uint flags;     // RADIX_FLAG_*
  uint stride;    // radix_hist, passes > 0: uints per pair (2, or 4 with 64-bit keys)
  uint pad0;
  uint pad1;
};

VKRT_NAMESPACE_END
#endif
