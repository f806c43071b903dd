// Key and pair types of radix_scatter (see radix_sort.h): RADIX_KEY64 for
// 64-bit keys, RADIX_INT64 to hold 64-bit quantities as uint64_t (one
// component per load or store on lavapipe instead of two).
#ifndef VKRT_RADIX_TYPES_GLSL
#define VKRT_RADIX_TYPES_GLSL

#ifdef RADIX_INT64
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#endif

// ---- Keys in the caller's arrays
#if defined(RADIX_KEY64) && defined(RADIX_INT64)
#define RADIX_KEY uint64_t
uint radix_key_word(RADIX_KEY key, uint w) { return uint(key >> (32u * w)); }
#elif defined(RADIX_KEY64)
#define RADIX_KEY uvec2
uint radix_key_word(RADIX_KEY key, uint w) { return w == 0u ? key.x : key.y; }
#else
#define RADIX_KEY uint
uint radix_key_word(RADIX_KEY key, uint w) { return key; }
#endif

uint radix_key_digit(RADIX_KEY key, uint pass) {
  return radix_word_digit(radix_key_word(key, radix_digit_word(pass)), pass);
}

// ---- Pairs {key, value} between passes: key first, so radix_hist reads a
// key's word w at uint index RADIX_PAIR_UINTS * i + w
#if defined(RADIX_KEY64) && defined(RADIX_INT64)
#define RADIX_PAIR u64vec2
#define RADIX_PAIR_KEY(p) (p).x
#define RADIX_PAIR_VALUE(p) uint((p).y)
#define RADIX_MAKE_PAIR(k, v) u64vec2(k, uint64_t(v))
#elif defined(RADIX_KEY64)
#define RADIX_PAIR uvec4
#define RADIX_PAIR_KEY(p) (p).xy
#define RADIX_PAIR_VALUE(p) (p).z
#define RADIX_MAKE_PAIR(k, v) uvec4(k, v, 0u)
#elif defined(RADIX_INT64)
#define RADIX_PAIR uint64_t
#define RADIX_PAIR_KEY(p) uint(p)
#define RADIX_PAIR_VALUE(p) uint((p) >> 32u)
#define RADIX_MAKE_PAIR(k, v) (uint64_t(k) | (uint64_t(v) << 32u))
#else
#define RADIX_PAIR uvec2
#define RADIX_PAIR_KEY(p) (p).x
#define RADIX_PAIR_VALUE(p) (p).y
#define RADIX_MAKE_PAIR(k, v) uvec2(k, v)
#endif

#endif
