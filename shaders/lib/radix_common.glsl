// Declarations shared by the radix sort shaders (see radix_sort.h). Define
// RADIX_KEY64 before including for 64-bit keys stored as uvec2 {lo, hi}.
#ifndef VKRT_RADIX_COMMON_GLSL
#define VKRT_RADIX_COMMON_GLSL
#include "radix_sort.h"

#ifdef RADIX_KEY64
#define RADIX_KEY uvec2
#else
#define RADIX_KEY uint
#endif

layout(push_constant, std430) uniform Push { RadixPush push; };

// Bits of this pass's digit: 8, fewer in the last pass of an odd key_bits.
int radix_digit_bits(uint pass) { return int(min(RADIX_DIGIT_BITS, push.key_bits - pass * RADIX_DIGIT_BITS)); }

// Digit `pass` of `key`. A digit never straddles the lo/hi words.
uint radix_digit(RADIX_KEY key, uint pass) {
  uint shift = pass * RADIX_DIGIT_BITS;
#ifdef RADIX_KEY64
  uint word = shift < 32u ? key.x : key.y;
  return bitfieldExtract(word, int(shift & 31u), radix_digit_bits(pass));
#else
  return bitfieldExtract(key, int(shift), radix_digit_bits(pass));
#endif
}

// True when every key has the same digit `pass`: `diff_bits` is the OR over
// all keys of key ^ key[0] (radix_hist of pass 0 accumulates it).
bool radix_pass_is_constant(uvec2 diff_bits, uint pass) {
  uint shift = pass * RADIX_DIGIT_BITS;
  uint word = shift < 32u ? diff_bits.x : diff_bits.y;
  return bitfieldExtract(word, int(shift & 31u), radix_digit_bits(pass)) == 0u;
}

// Start of columns[tile][digit][invocation] in the scratch buffer.
uint radix_column_offset(uint tiles) { return RADIX_HIST_OFFSET + RADIX_BUCKETS * tiles; }

// Workgroups are 1D: gl_LocalInvocationID.x is the invocation's index. (On
// lavapipe, gl_LocalInvocationIndex read after a barrier made the
// scatter loop 3-4x slower.)

// Index of this workgroup when the host split the groups over x and y.
uint radix_tile_id() { return gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x; }

// Makes this workgroup's shared-memory writes visible to all its invocations.
void radix_sync() {
  memoryBarrierShared();
  barrier();
}

#endif
