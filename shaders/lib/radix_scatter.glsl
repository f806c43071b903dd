// Downsweep of one radix sort pass: a stable scatter of each tile's pairs
// to offset[digit][tile] (reduce-then-scan, Merrill & Grimshaw 2011). No
// subgroup operations and no communication between workgroups: correct for
// any subgroup size, without forward-progress guarantees.
//
// Invocation t owns consecutive pairs of the tile. Its first key of digit d
// goes to base[d] + hist[d][tile] + columns[tile][d][t] (keys of d in the
// tile's earlier invocations); it then walks its pairs in input order, so
// within a digit the order is (tile, invocation, position) = input order:
// the pass is stable.
#include "radix_common.glsl"

layout(local_size_x_id = RADIX_SPEC_WG) in;
const uint WG = gl_WorkGroupSize.x;
const uint ITEMS = RADIX_TILE / WG;
const uint DIGITS_PER_INVOCATION = RADIX_BUCKETS / WG;

layout(std430, binding = RADIX_BINDING_SRC_KEYS) readonly buffer SrcKeys { RADIX_KEY src_keys[]; };
layout(std430, binding = RADIX_BINDING_SRC_VALUES) readonly buffer SrcValues { uint src_values[]; };
layout(std430, binding = RADIX_BINDING_DST_KEYS) writeonly buffer DstKeys { RADIX_KEY dst_keys[]; };
layout(std430, binding = RADIX_BINDING_DST_VALUES) writeonly buffer DstValues { uint dst_values[]; };
layout(std430, binding = RADIX_BINDING_SCRATCH) readonly buffer Scratch { uint scratch[]; };

shared uint s_next[RADIX_BUCKETS * WG];  // [digit][invocation]: where its next key goes
shared uint s_sum[WG];

// ---- A pass whose digit is the same for every key permutes nothing: copy,
// so that where the result lies never depends on the data.
void copy_tile(uint begin, uint end) {
  for (uint i = begin + gl_LocalInvocationID.x; i < end; i += WG) {
    dst_keys[i] = src_keys[i];
    dst_values[i] = src_values[i];
  }
}

// ---- Positions: exclusive scan of totals over digits (base), plus the
// tile's scanned histogram, plus the invocation's column offset
void load_positions(uint tile) {
  uint t = gl_LocalInvocationID.x;
  uint first = t * DIGITS_PER_INVOCATION;
  uint sum = 0u;
  for (uint k = 0u; k < DIGITS_PER_INVOCATION; ++k) sum += scratch[RADIX_TOTALS_OFFSET + first + k];
  s_sum[t] = sum;
  radix_sync();
  uint base = 0u;
  for (uint i = 0u; i < t; ++i) base += s_sum[i];
  uint columns = radix_column_offset(push.tiles) + tile * (RADIX_BUCKETS * WG / 2u);
  for (uint k = 0u; k < DIGITS_PER_INVOCATION; ++k) {
    uint d = first + k;
    uint start = base + scratch[RADIX_HIST_OFFSET + d * push.tiles + tile];
    for (uint c = 0u; c < WG; c += 2u) {
      uint packed = scratch[columns + (d * WG + c) / 2u];
      s_next[d * WG + c] = start + (packed & 0xffffu);
      s_next[d * WG + c + 1u] = start + (packed >> 16u);
    }
    base += scratch[RADIX_TOTALS_OFFSET + d];
  }
  radix_sync();
}

void main() {
  uint tile = radix_tile_id();
  if (tile >= push.tiles) return;  // whole workgroup: padding of a 2D split
  uint t = gl_LocalInvocationID.x;
  uint tile_begin = tile * RADIX_TILE;
  uint tile_end = min(tile_begin + RADIX_TILE, push.n);
  uvec2 diff_bits = uvec2(scratch[RADIX_DIFF_BITS_OFFSET], scratch[RADIX_DIFF_BITS_OFFSET + 1u]);
  if (radix_pass_is_constant(diff_bits, push.pass)) {  // uniform over the dispatch
    copy_tile(tile_begin, tile_end);
    return;
  }
  load_positions(tile);

  // ---- Scatter this invocation's pairs in input order
  uint begin = tile_begin + t * ITEMS;
  uint end = min(begin + ITEMS, tile_end);
  for (uint i = begin; i < end; ++i) {
    RADIX_KEY key = src_keys[i];
    uint slot = radix_digit(key, push.pass) * WG + t;
    uint pos = s_next[slot];
    s_next[slot] = pos + 1u;
    dst_keys[pos] = key;
    dst_values[pos] = src_values[i];
  }
}
