#version 460
// Upsweep of one radix sort pass (reduce step of reduce-then-scan,
// Merrill & Grimshaw, "High Performance and Scalable Radix Sorting", 2011):
// the digit histogram of one tile, as hist[digit][tile] (digit-major), and
// the tile's per-invocation column offsets that radix_scatter ranks with.
// Pass 0 also ORs key ^ key[0] into the diff bits, from which every later
// dispatch sees whether its digit is constant over all keys.
//
// Invocation t counts the digits of its own consecutive keys in its own
// column of s_count: no atomics, and no subgroup operations. Keys are read
// as uints: pair i's word w is words[i * push.stride + w] (stride 2 or 4;
// pass 0 reads the caller's keys, 1 or 2 uints each).
#extension GL_GOOGLE_include_directive : require
#include "radix_common.glsl"

layout(local_size_x_id = RADIX_SPEC_WG) in;
const uint WG = gl_WorkGroupSize.x;
const uint ITEMS = RADIX_TILE / WG;
const uint DIGITS_PER_INVOCATION = RADIX_BUCKETS / WG;

layout(std430, binding = RADIX_HIST_BINDING_WORDS) readonly buffer Words { uint words[]; };
layout(std430, binding = RADIX_HIST_BINDING_SCRATCH) buffer Scratch { uint scratch[]; };

shared uint s_count[RADIX_BUCKETS * WG];  // [digit][invocation]
shared uvec2 s_diff[WG];

// ---- Pass 0: OR the tile's key ^ key[0] into the global diff bits
void publish_diff_bits(uvec2 diff) {
  s_diff[gl_LocalInvocationID.x] = diff;
  radix_sync();
  if (gl_LocalInvocationID.x == 0u) {
    for (uint i = 1u; i < WG; ++i) diff |= s_diff[i];
    if (diff.x != 0u) atomicOr(scratch[RADIX_DIFF_BITS_OFFSET], diff.x);
    if (diff.y != 0u) atomicOr(scratch[RADIX_DIFF_BITS_OFFSET + 1u], diff.y);
  }
}

// ---- Count the digits of keys [begin, end) in column t. Four keys are
// loaded before they are counted (about 8% faster on lavapipe). Pass 0 may
// read 32-bit keys with stride 1; later passes read pairs.
void count(uint word, uint pass, uint t) { s_count[radix_word_digit(word, pass) * WG + t] += 1u; }

void count_digits(uint begin, uint end, uint t) {
  uint stride = push.stride, pass = push.pass, word = radix_digit_word(pass);
  uint i = begin;
  for (; i + 4u <= end; i += 4u) {
    uint w0 = words[i * stride + word], w1 = words[(i + 1u) * stride + word];
    uint w2 = words[(i + 2u) * stride + word], w3 = words[(i + 3u) * stride + word];
    count(w0, pass, t);
    count(w1, pass, t);
    count(w2, pass, t);
    count(w3, pass, t);
  }
  for (; i < end; ++i) count(words[i * stride + word], pass, t);
}

// Pass 0 reads the caller's keys (stride 1, or 2 for 64-bit keys) and also
// ORs key ^ key[0] into the diff bits.
void count_digits_pass0(uint begin, uint end, uint t) {
  uvec2 diff = uvec2(0u);
  if ((push.flags & RADIX_FLAG_KEY64) != 0u) {  // uniform
    uvec2 first = uvec2(words[0], words[1]);
    for (uint i = begin; i < end; ++i) {
      uvec2 key = uvec2(words[2u * i], words[2u * i + 1u]);
      count(key.x, 0u, t);
      diff |= key ^ first;
    }
  } else {
    uint first = words[0], i = begin;
    for (; i + 4u <= end; i += 4u) {
      uint k0 = words[i], k1 = words[i + 1u], k2 = words[i + 2u], k3 = words[i + 3u];
      count(k0, 0u, t);
      count(k1, 0u, t);
      count(k2, 0u, t);
      count(k3, 0u, t);
      diff.x |= (k0 ^ first) | (k1 ^ first) | (k2 ^ first) | (k3 ^ first);
    }
    for (; i < end; ++i) {
      count(words[i], 0u, t);
      diff.x |= words[i] ^ first;
    }
  }
  publish_diff_bits(diff);
}

void main() {
  uint tile = radix_tile_id();
  if (tile >= push.tiles) return;  // whole workgroup: padding of a 2D split
  if (push.pass > 0u) {            // pass 0 is still accumulating the diff bits
    uvec2 diff_bits = uvec2(scratch[RADIX_DIFF_BITS_OFFSET], scratch[RADIX_DIFF_BITS_OFFSET + 1u]);
    if (radix_pass_is_constant(diff_bits, push.pass)) return;  // uniform: radix_scatter copies
  }
  uint t = gl_LocalInvocationID.x;
  for (uint d = 0u; d < RADIX_BUCKETS; ++d) s_count[d * WG + t] = 0u;
  uint begin = tile * RADIX_TILE + t * ITEMS;
  uint end = min(begin + ITEMS, push.n);
  if (push.pass == 0u) count_digits_pass0(begin, end, t);  // uniform
  else count_digits(begin, end, t);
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
