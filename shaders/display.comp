#version 460
// The display pass: accumulation sums -> 8-bit display image (tone map or
// colour scale, then exact sRGB encoding). See shaders/shared/display_push.h.
#extension GL_GOOGLE_include_directive : require
#include "display_push.h"
#include "colour_scale.h"

layout(local_size_x = DISPLAY_WORKGROUP_SIZE, local_size_y = DISPLAY_WORKGROUP_SIZE) in;
layout(binding = DISPLAY_BINDING_ACCUM, rgba32f) uniform readonly image2D accum;
layout(binding = DISPLAY_BINDING_OUTPUT, rgba8) uniform writeonly image2D display;
layout(std430, binding = DISPLAY_BINDING_THRESHOLDS) readonly buffer Thresholds { float thresholds[]; };
layout(push_constant, std430) uniform Push { DisplayPush push; };

// The 8-bit sRGB code of linear x: the number of thresholds <= x (binary
// search over the sorted thresholds; NaN and x < thresholds[0] give 0).
uint srgb8(float x) {
  uint code = 0u;
  for (uint step = 128u; step > 0u; step >>= 1u)
    if (code + step <= SRGB8_THRESHOLDS && x >= thresholds[code + step - 1u]) code += step;
  return code;
}

// Codes as the rgba8 image's float values. (code + 0.25) / 255 instead of
// code / 255: the store's float -> 8-bit conversion then gives the code
// whether it rounds to nearest or towards zero (both are allowed).
vec3 encode(vec3 c) { return (vec3(srgb8(c.r), srgb8(c.g), srgb8(c.b)) + 0.25) / 255.0; }

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(display)))) return;
  precise vec4 s = imageLoad(accum, p);
  vec3 out_colour = vec3(0.0);
  if (s.w > 0.0) {
    if (push.mode == DISPLAY_TONE_MAPPED) {
      precise vec3 c = s.rgb / s.w * push.exposure_scale;
      if (push.curve == TONE_REINHARD) c = c / (1.0 + c);
      out_colour = encode(c);
    } else if (push.mode == DISPLAY_COLOUR) {
      precise vec3 c = s.rgb / s.w;
      out_colour = encode(c);
    } else {
      bool hits_only = push.mode == DISPLAY_SCALAR_HITS;
      float denominator = hits_only ? s.g : s.w;
      float coverage = hits_only ? s.g / s.w : 1.0;
      vec3 scaled = denominator > 0.0 ? colour_scale(s.r / denominator / push.range_max) : push.miss_colour.rgb;
      out_colour = mix(push.miss_colour.rgb, scaled, clamp(coverage, 0.0, 1.0));
    }
  }
  imageStore(display, p, vec4(out_colour, 1.0));
}
