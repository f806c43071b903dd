#version 460
// Wavefront stage 6: the film. One invocation per pixel of the wave: its
// samples' values, weighted by their reconstruction filter weights, added
// to its sums in the accumulation image in sample order (so the sums do
// not depend on how the samples were split into waves or tiles), and,
// with `aov`, the pixel-centre ray's record into the AOV images.
#extension GL_GOOGLE_include_directive : require
#include "wavefront.glsl"

layout(binding = WF_BINDING_ACCUM, rgba32f) uniform image2D accum;
layout(binding = WF_BINDING_AOV_HIT, rgba32ui) uniform writeonly uimage2D aov_hit;
layout(binding = WF_BINDING_AOV_NORMAL, rgba32ui) uniform writeonly uimage2D aov_normal;
layout(binding = WF_BINDING_AOV_ALBEDO, rgba32f) uniform writeonly image2D aov_albedo;

void main() {
  uint i = linear_invocation_id();
  if (i >= push.tile_pixels) return;
  ivec2 pixel = ivec2(pixel_of(push.tile_first + i));
  if (push.sample_count > 0u) {
    precise vec4 sums = push.sample_begin == 0u ? vec4(0.0) : imageLoad(accum, pixel);
    for (uint s = 0u; s < push.sample_count; ++s) {
      vec4 r = paths[i * push.sample_count + s].radiance;
      vec3 c = r.rgb;
      float w = r.w;
      sums += vec4(w * c, w);
    }
    imageStore(accum, pixel, sums);
  }
  if (push.aov != 0u) {
    AovPixel a = aov_records[i];
    imageStore(aov_albedo, pixel, a.albedo);
    imageStore(aov_hit, pixel, uvec4(floatBitsToUint(a.depth), a.prim, floatBitsToUint(a.u), floatBitsToUint(a.v)));
    imageStore(aov_normal, pixel, floatBitsToUint(a.normal));
  }
}
