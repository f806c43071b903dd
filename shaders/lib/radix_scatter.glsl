// One LSD pass of the radix sort: a stable scatter of each tile's pairs to
// the offsets the scan produced (reduce-then-scan, Merrill & Grimshaw 2011).
// No subgroup operations and no inter-workgroup communication: ranking is
// by per-invocation counters, so it is correct for any subgroup size.
//
// Invocation t owns the RADIX_ITEMS consecutive keys [t*ITEMS, (t+1)*ITEMS)
// of the tile and counts their digits in its own column of s_count (no
// atomics: nobody else writes it). An exclusive scan of each digit's row
// over the columns gives the rank of t's first key of that digit within
// the tile; t then walks its keys in order again. Order within a digit is
// (invocation, position), i.e. input order: the pass is stable.
#include "radix_sort.h"
#include "radix_common.glsl"

layout(local_size_x = RADIX_SCATTER_WG) in;

layout(std430, binding = RADIX_BINDING_SRC_KEYS) readonly buffer SrcKeys { RADIX_KEY src_keys[]; };
layout(std430, binding = RADIX_BINDING_SRC_VALUES) readonly buffer SrcValues { uint src_values[]; };
layout(std430, binding = RADIX_BINDING_DST_KEYS) writeonly buffer DstKeys { RADIX_KEY dst_keys[]; };
layout(std430, binding = RADIX_BINDING_DST_VALUES) writeonly buffer DstValues { uint dst_values[]; };
layout(std430, binding = RADIX_BINDING_SCRATCH) readonly buffer Scratch { uint scratch[]; };
layout(push_constant, std430) uniform Push { RadixPush push; };

const uint ROWS = RADIX_BUCKETS / 2u;  // two 16-bit digit counters per uint
const uint DIGITS_PER_INVOCATION = RADIX_BUCKETS / RADIX_SCATTER_WG;

shared uint s_count[ROWS * RADIX_SCATTER_WG];  // [digit >> 1][invocation]
shared uint s_offset[RADIX_BUCKETS];           // global start of the tile's run of each digit
shared uint s_sum[RADIX_SCATTER_WG];

// ---- Global offsets: exclusive scan of the pass's digit totals (over
// digits) plus the tile's exclusive scan over tiles (from radix_scan).
void load_offsets(uint tile) {
  uint t = gl_LocalInvocationIndex;
  uint first = t * DIGITS_PER_INVOCATION;
  uint totals = push.pass * RADIX_BUCKETS + first;
  uint sum = 0u;
  for (uint k = 0u; k < DIGITS_PER_INVOCATION; ++k) sum += scratch[totals + k];
  s_sum[t] = sum;
  radix_sync();
  uint base = 0u;
  for (uint i = 0u; i < t; ++i) base += s_sum[i];
  uint hist = RADIX_HIST_OFFSET + totals * push.tiles + tile;
  for (uint k = 0u; k < DIGITS_PER_INVOCATION; ++k) {
    s_offset[first + k] = base + scratch[hist + k * push.tiles];
    base += scratch[totals + k];
  }
}

// ---- A pass whose digit is the same for every key permutes nothing: copy.
// It still writes dst so that where the result lies never depends on data.
void copy_tile(uint begin, uint end) {
  for (uint i = begin + gl_LocalInvocationIndex; i < end; i += RADIX_SCATTER_WG) {
    dst_keys[i] = src_keys[i];
    dst_values[i] = src_values[i];
  }
}

void main() {
  uint tile = radix_tile_id();
  if (tile >= push.tiles) return;  // whole workgroup: padding of a 2D split
  uint t = gl_LocalInvocationIndex;
  uint tile_begin = tile * RADIX_TILE;
  uint tile_end = min(tile_begin + RADIX_TILE, push.n);
  uint d0 = radix_digit(src_keys[0], push.pass, push.key_bits);
  if (scratch[push.pass * RADIX_BUCKETS + d0] == push.n) {  // uniform over the dispatch
    copy_tile(tile_begin, tile_end);
    return;
  }

  // ---- Count the digits of this invocation's keys in its own column
  for (uint r = 0u; r < ROWS; ++r) s_count[r * RADIX_SCATTER_WG + t] = 0u;
  load_offsets(tile);
  uint begin = tile_begin + t * RADIX_ITEMS;
  uint end = min(begin + RADIX_ITEMS, tile_end);
  for (uint i = begin; i < end; ++i) {
    uint d = radix_digit(src_keys[i], push.pass, push.key_bits);
    s_count[(d >> 1u) * RADIX_SCATTER_WG + t] += 1u << ((d & 1u) * 16u);
  }
  radix_sync();

  // ---- Exclusive scan of each row over the invocations. Both 16-bit
  // halves scan at once: a digit's count in a tile is < 65536, no carry.
  for (uint r = t; r < ROWS; r += RADIX_SCATTER_WG) {
    uint running = 0u;
    for (uint c = 0u; c < RADIX_SCATTER_WG; ++c) {
      uint v = s_count[r * RADIX_SCATTER_WG + c];
      s_count[r * RADIX_SCATTER_WG + c] = running;
      running += v;
    }
  }
  radix_sync();

  // ---- Scatter in input order: rank = tile offset + rank within the tile
  for (uint i = begin; i < end; ++i) {
    RADIX_KEY key = src_keys[i];
    uint d = radix_digit(key, push.pass, push.key_bits);
    uint slot = (d >> 1u) * RADIX_SCATTER_WG + t;
    uint shift = (d & 1u) * 16u;
    uint packed = s_count[slot];
    s_count[slot] = packed + (1u << shift);
    uint pos = s_offset[d] + ((packed >> shift) & 0xffffu);
    dst_keys[pos] = key;
    dst_values[pos] = src_values[i];
  }
}
