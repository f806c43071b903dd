// Key access shared by the radix sort shaders (radix_sort.h). Define
// RADIX_KEY64 before including for 64-bit keys stored as uvec2 {lo, hi}.
#ifndef VKRT_RADIX_COMMON_GLSL
#define VKRT_RADIX_COMMON_GLSL

#ifdef RADIX_KEY64
#define RADIX_KEY uvec2
#else
#define RADIX_KEY uint
#endif

uint radix_passes(uint key_bits) { return (key_bits + RADIX_DIGIT_BITS - 1u) / RADIX_DIGIT_BITS; }

// Digit `pass` of `key`: bits [8 pass, 8 pass + 8), those at or above
// key_bits read as 0. A digit never straddles the lo/hi words.
uint radix_digit(RADIX_KEY key, uint pass, uint key_bits) {
  uint shift = pass * RADIX_DIGIT_BITS;
  int bits = int(min(RADIX_DIGIT_BITS, key_bits - shift));
#ifdef RADIX_KEY64
  uint word = shift < 32u ? key.x : key.y;
  return bitfieldExtract(word, int(shift & 31u), bits);
#else
  return bitfieldExtract(key, int(shift), bits);
#endif
}

// Index of this workgroup when the host split the groups over x and y.
uint radix_tile_id() { return gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x; }

// Makes this workgroup's shared-memory writes visible to all its invocations.
void radix_sync() {
  memoryBarrierShared();
  barrier();
}

#endif
