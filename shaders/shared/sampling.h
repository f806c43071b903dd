// Sample points in [0,1)^2 for supersampling, shared by the renderer (wf_generate.comp, wf_shade.comp) and the
// CPU reference renderer (host/render/cpu_render.cpp), so that both use the
// same points bit for bit. A point is named by its pixel, its sample index
// k in [0, spp) and a dimension pair d (d = 0: the position in the pixel's
// filter footprint; d = 1 + j: the j-th ambient-occlusion direction).
//
// Samplers (RenderParams::sampler_kind):
//   random      independent uniform points from a hash of (seed, pixel, d, k).
//   stratified  jittered grid of nx * ny = spp strata (nx the largest divisor
//               of spp not above sqrt(spp)): one point per stratum for any spp.
//               For d > 0 the strata are visited in a per-pixel permutation
//               (Kensler, "Correlated Multi-Jittered Sampling", 2013) so that
//               dimensions are not correlated.
//   r2          Roberts' R2 sequence (the 2D Kronecker sequence with the
//               plastic number), in 32-bit fixed point, with a per-pixel
//               random shift (Cranley-Patterson rotation) per dimension pair
//               and a per-pixel permutation of k for d > 0.
//   sobol       the first two Sobol dimensions, Owen-scrambled with Burley's
//               hash ("Practical Hash-based Owen Scrambling", JCGT 9(4),
//               2020), index shuffled per pixel and dimension pair (padding).
#ifndef VKRT_SAMPLING_H
#define VKRT_SAMPLING_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, SAMPLER_RANDOM, 0u);
VKRT_CONST(uint, SAMPLER_STRATIFIED, 1u);
VKRT_CONST(uint, SAMPLER_R2, 2u);
VKRT_CONST(uint, SAMPLER_SOBOL, 3u);

// 32-bit integer hash (lowbias32, C. Wellons).
VKRT_FN uint hash_u32(uint x) {
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}

VKRT_FN uint hash_combine(uint seed, uint value) { return hash_u32(seed ^ (value * 0x9e3779b9u + 0x632be5abu)); }

// The largest float below 1.
VKRT_CONST(float, ONE_MINUS_EPSILON, 0.99999994f);

// The top 24 bits as a float in [0, 1).
VKRT_FN float unit_float(uint x) { return float(x >> 8u) * (1.0f / 16777216.0f); }

// One seed per pixel and dimension pair.
VKRT_FN uint pixel_seed(uint seed, uvec2 pixel, uint dim) {
  return hash_combine(hash_combine(hash_combine(seed, pixel.x), pixel.y), dim);
}

// A pseudo-random permutation of [0, n) applied to i < n (Kensler 2013,
// cycle walking over the next power of two).
VKRT_FN uint permute_index(uint i, uint n, uint p) {
  if (n <= 1u) return 0u;
  uint w = n - 1u;
  w |= w >> 1u;
  w |= w >> 2u;
  w |= w >> 4u;
  w |= w >> 8u;
  w |= w >> 16u;
  do {
    i ^= p;
    i *= 0xe170893du;
    i ^= p >> 16u;
    i ^= (i & w) >> 4u;
    i ^= p >> 8u;
    i *= 0x0929eb3fu;
    i ^= p >> 23u;
    i ^= (i & w) >> 1u;
    i *= 1u | (p >> 27u);
    i *= 0x6935fa69u;
    i ^= (i & w) >> 11u;
    i *= 0x74dcb303u;
    i ^= (i & w) >> 2u;
    i *= 0x9e501cc3u;
    i ^= (i & w) >> 2u;
    i *= 0xc860a3dfu;
    i &= w;
    i ^= i >> 5u;
  } while (i >= n);
  return (i + p % n) % n;  // p % n first: i + p must not wrap around 2^32
}

// Columns of the stratified grid: the largest divisor of spp <= sqrt(spp).
VKRT_FN uint strata_columns(uint spp) {
  uint nx = uint(sqrt(float(spp)));
  while (nx * nx > spp) nx--;
  while ((nx + 1u) * (nx + 1u) <= spp) nx++;
  while (nx > 1u && spp % nx != 0u) nx--;
  return nx < 1u ? 1u : nx;
}

VKRT_FN vec2 random_point(uint ps, uint k) {
  return vec2(unit_float(hash_combine(ps, 2u * k)), unit_float(hash_combine(ps, 2u * k + 1u)));
}

// The point at `jitter` in [0,1)^2 inside stratum s of an nx x ny grid.
VKRT_FN vec2 stratum_point(uint s, uint nx, uint ny, vec2 jitter) {
  vec2 p = vec2((float(s % nx) + jitter.x) / float(nx), (float(s / nx) + jitter.y) / float(ny));
  // (nx - 1 + jitter) / nx can round up to 1: keep the point below 1.
  return min(p, vec2(ONE_MINUS_EPSILON));
}

VKRT_FN vec2 stratified_point(uint ps, uint k, uint spp, uint dim) {
  uint nx = strata_columns(spp);
  uint s = dim == 0u ? k : permute_index(k, spp, hash_u32(ps));
  return stratum_point(s, nx, spp / nx, random_point(ps, s));
}

VKRT_FN vec2 r2_point(uint ps, uint k, uint spp, uint dim) {
  uint i = dim == 0u ? k : permute_index(k, spp, hash_u32(ps));
  // 2^32 / plastic number and 2^32 / plastic number^2, rounded down.
  uint x = hash_combine(ps, 0x52325232u) + i * 3242174889u;
  uint y = hash_combine(ps, 0x23522352u) + i * 2447445413u;
  return vec2(unit_float(x), unit_float(y));
}

// Sobol dimension 1 (dimension 0 is the bit-reversed index).
VKRT_FN uint sobol_dim1(uint i) {
  uint v = 0x80000000u;
  uint x = 0u;
  for (; i != 0u; i >>= 1u) {
    if ((i & 1u) != 0u) x ^= v;
    v ^= v >> 1u;
  }
  return x;
}

// Laine-Karras style permutation with Burley's (2020) constants: an Owen
// scramble of the bit-reversed value.
VKRT_FN uint laine_karras_permutation(uint x, uint seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

VKRT_FN uint nested_uniform_scramble(uint x, uint seed) {
  return bitfieldReverse(laine_karras_permutation(bitfieldReverse(x), seed));
}

VKRT_FN vec2 sobol_point(uint ps, uint k) {
  uint i = nested_uniform_scramble(k, hash_combine(ps, 0x50b01u));
  uint x = nested_uniform_scramble(bitfieldReverse(i), hash_combine(ps, 0x50b02u));
  uint y = nested_uniform_scramble(sobol_dim1(i), hash_combine(ps, 0x50b03u));
  return vec2(unit_float(x), unit_float(y));
}

// The point of sample k (of spp) of `pixel` in dimension pair `dim`.
VKRT_FN vec2 sample_point(uint sampler_kind, uint seed, uvec2 pixel, uint k, uint spp, uint dim) {
  uint ps = pixel_seed(seed, pixel, dim);
  if (sampler_kind == SAMPLER_STRATIFIED) return stratified_point(ps, k, spp, dim);
  if (sampler_kind == SAMPLER_R2) return r2_point(ps, k, spp, dim);
  if (sampler_kind == SAMPLER_SOBOL) return sobol_point(ps, k);
  return random_point(ps, k);
}

VKRT_NAMESPACE_END
#endif
