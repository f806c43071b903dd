// Sampling emissive triangles, shared by the shaders and the CPU renderer:
// picking one in proportion to its power from an alias table (built by
// host/render/light_distribution.cpp), a uniform point on it, and the
// conversion of its area density to a solid-angle density.
//
// Alias table (A. J. Walker, 1977; M. D. Vose, "A Linear Algorithm for
// Generating Random Numbers with a Given Distribution", IEEE TSE 17(9),
// 1991): one entry per emissive triangle, in the caller's order (index k is
// the caller's k-th emissive triangle). A slot s is drawn uniformly from
// [0, n); it gives s with probability entry[s].keep and entry[s].alias
// otherwise. Each entry also holds the probabilities of picking s and of
// picking its alias, so that one read gives the pick and its probability,
// and entry[k].pdf is the probability of picking k (what MIS needs when a
// BSDF ray hits emissive triangle k).
//
// The slot takes 32 bits of the sample: u.x's 24 bits and the top 8 of u.y's
// make r, the slot is (r * n) >> 32, and the remaining 16 bits of u.y choose
// between the slot and its alias. So slots are uniform within n / 2^32
// (2.3e-4 of 1/n at a million triangles), where u.x alone would give n / 2^24
// (6% at a million).
//
// Points: A. Heitz, "A Low-Distortion Map Between Triangle and Square" (2019),
// in pbrt-v4's form: area-preserving (uniform), and it keeps the
// stratification of the square better than the square-root parametrisation.
#ifndef VKRT_LIGHT_SAMPLING_H
#define VKRT_LIGHT_SAMPLING_H
#include "glsl_cpp.h"
#include "sampling.h"
VKRT_NAMESPACE_BEGIN

struct LightAliasEntry {  // std430, 16 bytes
  float keep;       // probability that slot s gives s rather than its alias, in [0, 1]
  uint alias;
  float pdf;        // probability of picking s
  float alias_pdf;  // probability of picking alias
};

struct GpuLightDistribution {  // std430 / push constants, 16 bytes
  uint count;         // entries; 0: nothing to pick
  float total_power;  // sum of the powers the table was built from
  uint reserved0;
  uint reserved1;
};

struct LightSlot {
  uint slot;
  float side;  // in [0, 1): below entry[slot].keep picks slot, else its alias
};

struct LightPick {
  uint index;
  float probability;
};

// The slot (of count > 0) and the side for u in [0,1)^2.
VKRT_FN LightSlot light_slot(uint count, vec2 u) {
  u = clamp(u, vec2(0.0f), vec2(ONE_MINUS_EPSILON));
  uint r = (uint(u.x * 16777216.0f) << 8u) | uint(u.y * 256.0f);
  uint msb, lsb;
  umulExtended(r, count, msb, lsb);
  LightSlot s;
  s.slot = msb;
  s.side = fract(u.y * 256.0f);
  return s;
}

// The pick from the entry read at s.slot.
VKRT_FN LightPick light_pick(LightAliasEntry entry, LightSlot s) {
  bool keep = s.side < entry.keep;
  LightPick p;
  p.index = keep ? s.slot : entry.alias;
  p.probability = keep ? entry.pdf : entry.alias_pdf;
  return p;
}

// Barycentrics (b1, b2) of vertices 1 and 2 (a hit's u and v) of a point
// uniform over the triangle for u uniform over [0,1)^2; b1, b2 >= 0 and
// b1 + b2 <= 1.
VKRT_FN vec2 triangle_sample_barycentrics(vec2 u) {
  if (u.x < u.y) {
    float b1 = 0.5f * u.x;
    return vec2(b1, u.y - b1);
  }
  float b2 = 0.5f * u.y;
  return vec2(u.x - b2, b2);
}

VKRT_FN vec3 triangle_point(vec3 v0, vec3 v1, vec3 v2, vec2 b) { return v0 + b.x * (v1 - v0) + b.y * (v2 - v0); }

VKRT_FN float triangle_area(vec3 v0, vec3 v1, vec3 v2) { return 0.5f * length(cross(v1 - v0, v2 - v0)); }

// A density per unit area at a light point as a density per solid angle seen
// from a point dist2 away (squared distance), cos_light the cosine between
// the light's normal and the direction between the points:
//   pdf_sa = pdf_area * dist^2 / |cos theta_light|.
// 0 where the light is seen edge-on or the points coincide (the sample
// carries no light; callers skip it), never infinite or NaN.
VKRT_FN float pdf_area_to_solid_angle(float pdf_area, float dist2, float cos_light) {
  float c = abs(cos_light);
  if (!(c > 0.0f) || !(dist2 > 0.0f)) return 0.0f;
  float pdf = pdf_area * dist2 / c;
  return pdf <= 3.0e38f ? pdf : 0.0f;
}

VKRT_NAMESPACE_END
#endif
