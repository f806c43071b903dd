#version 460
#extension GL_GOOGLE_include_directive : require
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
//
// Defines: RADIX_KEY64 (64-bit keys), RADIX_INT64 (64-bit quantities as
// uint64_t). Specialization: SRC_PAIRS / DST_PAIRS choose between the
// caller's separate key and value arrays and interleaved pairs.
#include "radix_common.glsl"
#include "radix_types.glsl"

layout(local_size_x_id = RADIX_SPEC_WG) in;
layout(constant_id = RADIX_SPEC_SRC_PAIRS) const bool SRC_PAIRS = false;
layout(constant_id = RADIX_SPEC_DST_PAIRS) const bool DST_PAIRS = false;
const uint WG = gl_WorkGroupSize.x;
const uint ITEMS = RADIX_TILE / WG;
const uint DIGITS_PER_INVOCATION = RADIX_BUCKETS / WG;

layout(std430, binding = RADIX_BINDING_SRC_KEYS) readonly buffer SrcKeys { RADIX_KEY src_keys[]; };
layout(std430, binding = RADIX_BINDING_SRC_VALUES) readonly buffer SrcValues { uint src_values[]; };
layout(std430, binding = RADIX_BINDING_DST_KEYS) writeonly buffer DstKeys { RADIX_KEY dst_keys[]; };
layout(std430, binding = RADIX_BINDING_DST_VALUES) writeonly buffer DstValues { uint dst_values[]; };
layout(std430, binding = RADIX_BINDING_SRC_PAIRS) readonly buffer SrcPairs { RADIX_PAIR src_pairs[]; };
layout(std430, binding = RADIX_BINDING_DST_PAIRS) writeonly buffer DstPairs { RADIX_PAIR dst_pairs[]; };
layout(std430, binding = RADIX_BINDING_SCRATCH) readonly buffer Scratch { uint scratch[]; };

shared uint s_next[RADIX_BUCKETS * WG];  // [digit][invocation]: where its next pair goes
shared uint s_sum[WG];

// ---- Element access in either layout (SRC_PAIRS / DST_PAIRS fold away)
void load_pair(uint i, out RADIX_KEY key, out uint value) {
  if (SRC_PAIRS) {
    RADIX_PAIR p = src_pairs[i];
    key = RADIX_PAIR_KEY(p);
    value = RADIX_PAIR_VALUE(p);
  } else {
    key = src_keys[i];
    value = src_values[i];
  }
}

void store_pair(uint i, RADIX_KEY key, uint value) {
  if (DST_PAIRS) {
    dst_pairs[i] = RADIX_MAKE_PAIR(key, value);
  } else {
    dst_keys[i] = key;
    dst_values[i] = value;
  }
}

// ---- Constant digit (or RADIX_FLAG_COPY): nothing moves. Copy anyway so
// that where the result lies never depends on the data.
void copy_tile(uint begin, uint end) {
  for (uint i = begin + gl_LocalInvocationID.x; i < end; i += WG) {
    RADIX_KEY key;
    uint value;
    load_pair(i, key, value);
    store_pair(i, key, value);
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

// Sends one pair to the next position of its digit in column t.
void scatter(RADIX_KEY key, uint value, uint t) {
  uint slot = radix_key_digit(key, push.pass) * WG + t;
  uint pos = s_next[slot];
  s_next[slot] = pos + 1u;
  store_pair(pos, key, value);
}

void main() {
  uint tile = radix_tile_id();
  if (tile >= push.tiles) return;  // whole workgroup: padding of a 2D split
  uint t = gl_LocalInvocationID.x;
  uint tile_begin = tile * RADIX_TILE;
  uint tile_end = min(tile_begin + RADIX_TILE, push.n);
  uvec2 diff_bits = uvec2(scratch[RADIX_DIFF_BITS_OFFSET], scratch[RADIX_DIFF_BITS_OFFSET + 1u]);
  if ((push.flags & RADIX_FLAG_COPY) != 0u || radix_pass_is_constant(diff_bits, push.pass)) {  // uniform
    copy_tile(tile_begin, tile_end);
    return;
  }
  load_positions(tile);

  // ---- Scatter this invocation's pairs in input order, loading four at a
  // time (about 5% faster on lavapipe)
  uint begin = tile_begin + t * ITEMS;
  uint end = min(begin + ITEMS, tile_end);
  uint i = begin;
  RADIX_KEY k0, k1, k2, k3;
  uint v0, v1, v2, v3;
  for (; i + 4u <= end; i += 4u) {
    load_pair(i, k0, v0);
    load_pair(i + 1u, k1, v1);
    load_pair(i + 2u, k2, v2);
    load_pair(i + 3u, k3, v3);
    scatter(k0, v0, t);  // in order: equal digits take consecutive positions
    scatter(k1, v1, t);
    scatter(k2, v2, t);
    scatter(k3, v3, t);
  }
  for (; i < end; ++i) {
    load_pair(i, k0, v0);
    scatter(k0, v0, t);
  }
}
