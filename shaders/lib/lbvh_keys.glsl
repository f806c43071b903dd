// The sorted Morton keys as the LBVH hierarchy passes read them, and
// Karras's delta. The including shader declares `keys[]` (uint words) and
// `push` (LbvhPush) before including this file.
#ifndef VKRT_LBVH_KEYS_GLSL
#define VKRT_LBVH_KEYS_GLSL

int clz32(uint x) { return 31 - findMSB(x); }  // findMSB(0) = -1 -> 32

// The key of sorted position i as (lo, hi); hi = 0 for 30-bit codes.
uvec2 key_at(int i) {
  return push.morton_bits == 30u ? uvec2(keys[i], 0u) : uvec2(keys[2 * i], keys[2 * i + 1]);
}

// Common prefix length of the codes at i (key_i, already loaded) and j;
// -1 when j is outside [0, n-1]. key_bits: 32 for 30-bit codes, 64 for
// 63-bit. Equal codes are told apart by their index: delta(i, j) =
// key_bits + clz(i ^ j) (HARD_CASES.md), so every delta between different
// positions is distinct from its neighbours'.
int delta(int i, uvec2 key_i, int j) {
  if (j < 0 || j >= int(push.count)) return -1;
  uvec2 x = key_i ^ key_at(j);
  int key_bits = push.morton_bits == 30u ? 32 : 64;
  if (x.y != 0u) return clz32(x.y);                          // only with 64-bit keys
  if (x.x != 0u) return key_bits - 32 + clz32(x.x);
  return key_bits + clz32(uint(i ^ j));
}

#endif
