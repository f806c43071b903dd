// Declarations shared by the radix sort shaders (see radix_sort.h).
#ifndef VKRT_RADIX_COMMON_GLSL
#define VKRT_RADIX_COMMON_GLSL
#include "radix_sort.h"

layout(push_constant, std430) uniform Push { RadixPush push; };

// Bits of this pass's digit: 8, fewer in the last pass of an odd key_bits.
int radix_digit_bits(uint pass) { return int(min(RADIX_DIGIT_BITS, push.key_bits - pass * RADIX_DIGIT_BITS)); }

// Which 32-bit word of a key holds digit `pass` (digits never straddle).
uint radix_digit_word(uint pass) { return pass * RADIX_DIGIT_BITS / 32u; }

// Digit `pass` taken from the key's word radix_digit_word(pass).
uint radix_word_digit(uint word, uint pass) {
  return bitfieldExtract(word, int((pass * RADIX_DIGIT_BITS) & 31u), radix_digit_bits(pass));
}

// True when every key has the same digit `pass`: `diff_bits` is the OR over
// all keys of key ^ key[0] (radix_hist of pass 0 accumulates it).
bool radix_pass_is_constant(uvec2 diff_bits, uint pass) {
  return radix_word_digit(radix_digit_word(pass) == 0u ? diff_bits.x : diff_bits.y, pass) == 0u;
}

// Start of columns[tile][digit][invocation] in the scratch buffer.
uint radix_column_offset(uint tiles) { return RADIX_HIST_OFFSET + RADIX_BUCKETS * tiles; }

// Workgroups are 1D: gl_LocalInvocationID.x is the invocation's index. (On
// lavapipe, gl_LocalInvocationIndex read after a barrier made the scatter
// loop 3-4x slower.)

// Index of this workgroup when the host split the groups over x and y.
uint radix_tile_id() { return gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x; }

// Makes this workgroup's shared-memory writes visible to all its invocations.
void radix_sync() {
  memoryBarrierShared();
  barrier();
}

#endif
