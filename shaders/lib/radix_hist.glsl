// Upsweep of one radix sort pass (reduce step of reduce-then-scan,
// Merrill & Grimshaw, "High Performance and Scalable Radix Sorting", 2011):
// the digit histogram of one tile, as hist[digit][tile] (digit-major), and
// the tile's per-invocation column offsets that radix_scatter ranks with.
// Pass 0 also ORs key ^ key[0] into the diff bits, from which every
// later dispatch sees whether its digit is constant over all keys.
//
// Invocation t counts the digits of its own consecutive keys in its own
// column of s_count: no atomics, and no subgroup operations.
#include "radix_common.glsl"

layout(local_size_x_id = RADIX_SPEC_WG) in;
const uint WG = gl_WorkGroupSize.x;
const uint ITEMS = RADIX_TILE / WG;
const uint DIGITS_PER_INVOCATION = RADIX_BUCKETS / WG;

layout(std430, binding = RADIX_HIST_BINDING_KEYS) readonly buffer Keys { RADIX_KEY keys[]; };
layout(std430, binding = RADIX_HIST_BINDING_SCRATCH) buffer Scratch { uint scratch[]; };

shared uint s_count[RADIX_BUCKETS * WG];  // [digit][invocation]
shared uvec2 s_diff_bits[WG];

// ---- Pass 0: OR the tile's key ^ key[0] into the global diff bits
void publish_diff_bits(uvec2 diff_bits) {
  s_diff_bits[gl_LocalInvocationID.x] = diff_bits;
  radix_sync();
  if (gl_LocalInvocationID.x == 0u) {
    for (uint i = 1u; i < WG; ++i) diff_bits |= s_diff_bits[i];
    if (diff_bits.x != 0u) atomicOr(scratch[RADIX_DIFF_BITS_OFFSET], diff_bits.x);
    if (diff_bits.y != 0u) atomicOr(scratch[RADIX_DIFF_BITS_OFFSET + 1u], diff_bits.y);
  }
}

void main() {
  uint tile = radix_tile_id();
  if (tile >= push.tiles) return;  // whole workgroup: padding of a 2D split
  if (push.pass > 0u) {  // pass 0 is still accumulating the diff bits
    uvec2 diff_bits = uvec2(scratch[RADIX_DIFF_BITS_OFFSET], scratch[RADIX_DIFF_BITS_OFFSET + 1u]);
    if (radix_pass_is_constant(diff_bits, push.pass)) return;  // uniform: radix_scatter copies
  }
  uint t = gl_LocalInvocationID.x;

  // ---- Count the digits of this invocation's keys in its own column
  for (uint d = 0u; d < RADIX_BUCKETS; ++d) s_count[d * WG + t] = 0u;
  uint begin = tile * RADIX_TILE + t * ITEMS;
  uint end = min(begin + ITEMS, push.n);
  RADIX_KEY first = keys[0];
  RADIX_KEY differ = RADIX_KEY(0u);
  for (uint i = begin; i < end; ++i) {
    RADIX_KEY key = keys[i];
    s_count[radix_digit(key, push.pass) * WG + t] += 1u;
    differ |= key ^ first;
  }
  if (push.pass == 0u) {
#ifdef RADIX_KEY64
    publish_diff_bits(differ);
#else
    publish_diff_bits(uvec2(differ, 0u));
#endif
  }
  radix_sync();

  // ---- Exclusive scan of each digit's row over the invocations: the
  // columns (two 16-bit counts per uint) and the tile's total
  uint columns = radix_column_offset(push.tiles) + tile * (RADIX_BUCKETS * WG / 2u);
  for (uint k = 0u; k < DIGITS_PER_INVOCATION; ++k) {
    uint d = t * DIGITS_PER_INVOCATION + k;
    uint running = 0u;
    for (uint c = 0u; c < WG; c += 2u) {
      uint a = s_count[d * WG + c];
      uint b = s_count[d * WG + c + 1u];
      scratch[columns + (d * WG + c) / 2u] = running | ((running + a) << 16u);
      running += a + b;
    }
    scratch[RADIX_HIST_OFFSET + d * push.tiles + tile] = running;
  }
}
