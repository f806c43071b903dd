// Punctual lights (KHR_lights_punctual) as the render pass reads them
// (std430), and what a light sends to a point: shared by the shaders and
// the CPU mirror. Units as the extension defines them: a directional light's
// intensity is illuminance (lux) on a surface facing it, a point or spot
// light's is luminous intensity (candela); vkrt renders radiometric values
// with the same numbers (1 lux -> irradiance 1).
#ifndef VKRT_LIGHTS_H
#define VKRT_LIGHTS_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, LIGHT_DIRECTIONAL, 0u);
VKRT_CONST(uint, LIGHT_POINT, 1u);
VKRT_CONST(uint, LIGHT_SPOT, 2u);

struct GpuLight {
  vec4 position;   // xyz world position (point, spot); w: range (0: infinite)
  vec4 direction;  // xyz unit direction the light shines (directional, spot); w: spot angle scale
  vec4 intensity;  // rgb colour x intensity; w: spot angle offset
  uint type;       // LIGHT_*
  uint pad0;
  uint pad1;
  uint pad2;
};

// What reaches point p from a light: the unit direction towards it, the
// incident irradiance on a surface facing that direction (rgb), and how far
// a shadow ray must go (inf for a directional light).
struct LightIncidence {
  vec3 wi;
  vec3 irradiance;
  float distance;
};

// KHR_lights_punctual's spot cone: scale = 1 / max(0.001, cos(inner) -
// cos(outer)), offset = -cos(outer) * scale; attenuation = clamp(cd * scale
// + offset, 0, 1)^2 with cd the cosine to the spot's axis.
VKRT_FN vec2 spot_scale_offset(float inner_cone, float outer_cone) {
  float scale = 1.0f / max(0.001f, cos(inner_cone) - cos(outer_cone));
  return vec2(scale, -cos(outer_cone) * scale);
}

// The extension's recommended range window: max(min(1 - (d / range)^4, 1), 0) / d^2.
VKRT_FN float distance_attenuation(float d, float range) {
  float inv_d2 = 1.0f / max(d * d, 1e-20f);
  if (!(range > 0.0f)) return inv_d2;
  float r = d / range;
  return clamp(1.0f - r * r * r * r, 0.0f, 1.0f) * inv_d2;
}

VKRT_FN LightIncidence light_incidence(GpuLight l, vec3 p) {
  LightIncidence li;
  if (l.type == LIGHT_DIRECTIONAL) {
    li.wi = -vec3(l.direction.x, l.direction.y, l.direction.z);
    li.irradiance = vec3(l.intensity.x, l.intensity.y, l.intensity.z);
    li.distance = 1.0f / 0.0f;
    return li;
  }
  vec3 to_light = vec3(l.position.x, l.position.y, l.position.z) - p;
  float d = length(to_light);
  li.wi = d > 0.0f ? to_light / d : vec3(0.0f, 0.0f, 1.0f);
  li.distance = d;
  float a = distance_attenuation(d, l.position.w);
  if (l.type == LIGHT_SPOT) {
    float cd = dot(vec3(l.direction.x, l.direction.y, l.direction.z), -li.wi);
    float s = clamp(cd * l.direction.w + l.intensity.w, 0.0f, 1.0f);
    a *= s * s;
  }
  li.irradiance = vec3(l.intensity.x, l.intensity.y, l.intensity.z) * a;
  return li;
}

VKRT_FN float luminance(vec3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

VKRT_NAMESPACE_END
#endif
