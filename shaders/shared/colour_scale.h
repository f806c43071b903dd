// The colour scale of the scalar view modes (heat maps, depth, BVH depth),
// shared by the display pass and the overlay's legend: matplotlib's viridis
// (perceptually uniform, readable in grey and by most colour-blind
// viewers) at nine evenly spaced stops, in display (sRGB-encoded) space,
// linearly interpolated between them.
#ifndef VKRT_COLOUR_SCALE_H
#define VKRT_COLOUR_SCALE_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, COLOUR_SCALE_STOPS, 9u);

VKRT_FN vec3 colour_scale_stop(uint i) {
  if (i == 0u) return vec3(68.0f, 1.0f, 84.0f) / 255.0f;
  if (i == 1u) return vec3(71.0f, 44.0f, 122.0f) / 255.0f;
  if (i == 2u) return vec3(59.0f, 81.0f, 139.0f) / 255.0f;
  if (i == 3u) return vec3(44.0f, 113.0f, 142.0f) / 255.0f;
  if (i == 4u) return vec3(33.0f, 144.0f, 141.0f) / 255.0f;
  if (i == 5u) return vec3(39.0f, 173.0f, 129.0f) / 255.0f;
  if (i == 6u) return vec3(92.0f, 200.0f, 99.0f) / 255.0f;
  if (i == 7u) return vec3(170.0f, 220.0f, 50.0f) / 255.0f;
  return vec3(253.0f, 231.0f, 37.0f) / 255.0f;
}

// t in [0, 1] (clamped; NaN gives the bottom colour).
VKRT_FN vec3 colour_scale(float t) {
  float x = t > 0.0f ? min(t, 1.0f) * float(COLOUR_SCALE_STOPS - 1u) : 0.0f;
  uint i = min(uint(x), COLOUR_SCALE_STOPS - 2u);
  return mix(colour_scale_stop(i), colour_scale_stop(i + 1u), x - float(i));
}

VKRT_NAMESPACE_END
#endif
