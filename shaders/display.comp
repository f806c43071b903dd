#version 460
// The display pass: accumulation sums -> 8-bit display image (tone map or
// colour scale, then exact sRGB encoding). See shaders/shared/display_push.h.
#extension GL_GOOGLE_include_directive : require
#include "display_push.h"
#include "colour_scale.h"

layout(local_size_x = DISPLAY_WORKGROUP_SIZE, local_size_y = DISPLAY_WORKGROUP_SIZE) in;
layout(binding = DISPLAY_BINDING_ACCUM, rgba32f) uniform readonly image2D accum;
// The display image (R8G8B8A8_UNORM, blitted into the window) through its
// R8G8B8A8_UINT view: 8-bit codes are stored exactly.
layout(binding = DISPLAY_BINDING_OUTPUT, rgba8ui) uniform writeonly uimage2D display;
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

uvec3 encode(vec3 c) { return uvec3(srgb8(c.r), srgb8(c.g), srgb8(c.b)); }

// A display-space colour (the colour scale's) as codes, rounded to nearest.
uvec3 codes(vec3 display_colour) { return uvec3(round(clamp(display_colour, 0.0, 1.0) * 255.0)); }

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(display)))) return;
  precise vec4 s = imageLoad(accum, p);
  uvec3 out_codes = uvec3(0u);
  if (s.w > 0.0) {
    if (push.mode == DISPLAY_TONE_MAPPED) {
      precise vec3 c = s.rgb / s.w * push.exposure_scale;
      out_codes = encode(vec3(tone_curve(c.r, push.curve), tone_curve(c.g, push.curve), tone_curve(c.b, push.curve)));
    } else if (push.mode == DISPLAY_COLOUR) {
      precise vec3 c = s.rgb / s.w;
      out_codes = encode(c);
    } else {
      bool hits_only = push.mode == DISPLAY_SCALAR_HITS;
      float denominator = hits_only ? s.g : s.w;
      float coverage = hits_only ? s.g / s.w : 1.0;
      vec3 scaled = denominator > 0.0 ? colour_scale(s.r / denominator / push.range_max) : push.miss_colour.rgb;
      out_codes = codes(mix(push.miss_colour.rgb, scaled, clamp(coverage, 0.0, 1.0)));
    }
  }
  imageStore(display, p, uvec4(out_codes, 255u));
}
