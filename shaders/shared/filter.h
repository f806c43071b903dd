// Pixel reconstruction filters, shared by the renderer (wf_generate.comp) and the CPU reference.
// Weighted accumulation: sample offsets are uniform over the filter's square
// support [-r, r]^2 around the pixel centre, and a pixel's value is
// sum(w_i * L_i) / sum(w_i) with w_i = f(dx) * f(dy). Each 1D f integrates to
// one over [-r, r] (tested):
//   box       r = 0.5   f(x) = 1 / (2r)
//   tent      r = 1.0   f(x) = (1 - |x| / r) / r
//   gaussian  r = 1.5   f(x) = (exp(-x^2 / 2s^2) - exp(-r^2 / 2s^2)) / c,  s = 0.5,
//             c = s sqrt(2 pi) erf(r / (s sqrt 2)) - 2 r exp(-r^2 / 2s^2)
#ifndef VKRT_FILTER_H
#define VKRT_FILTER_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, FILTER_BOX, 0u);
VKRT_CONST(uint, FILTER_TENT, 1u);
VKRT_CONST(uint, FILTER_GAUSSIAN, 2u);

VKRT_CONST(float, GAUSSIAN_SIGMA, 0.5f);
VKRT_CONST(float, GAUSSIAN_NORMALISATION, 1.2166034551268203f);

VKRT_FN float filter_radius(uint filter_kind) {
  if (filter_kind == FILTER_TENT) return 1.0f;
  if (filter_kind == FILTER_GAUSSIAN) return 1.5f;
  return 0.5f;
}

// The 1D filter at offset x (|x| <= radius) from the pixel centre.
VKRT_FN float filter_1d(uint filter_kind, float x) {
  float r = filter_radius(filter_kind);
  if (abs(x) > r) return 0.0f;
  if (filter_kind == FILTER_TENT) return (1.0f - abs(x) / r) / r;
  if (filter_kind == FILTER_GAUSSIAN) {
    float s2 = 2.0f * GAUSSIAN_SIGMA * GAUSSIAN_SIGMA;
    return max(exp(-x * x / s2) - exp(-r * r / s2), 0.0f) / GAUSSIAN_NORMALISATION;
  }
  return 0.5f / r;
}

// The offset from the pixel centre of a sample point u in [0,1)^2.
VKRT_FN vec2 filter_offset(uint filter_kind, vec2 u) { return (2.0f * u - 1.0f) * filter_radius(filter_kind); }

// The weight of a sample at that offset; never exactly zero, so that a pixel
// whose samples all fall on the support's rim still gets a value.
VKRT_FN float filter_weight(uint filter_kind, vec2 offset) {
  return max(filter_1d(filter_kind, offset.x) * filter_1d(filter_kind, offset.y), 1e-20f);
}

VKRT_NAMESPACE_END
#endif
