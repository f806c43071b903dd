#version 460
// LBVH pass 1b (one invocation): decodes the centroid bounds and computes
// the exact quantisation scale 2^bits / extent per axis.
#extension GL_GOOGLE_include_directive : require
#include "lbvh.h"

layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Bounds { LbvhBounds bounds; };
layout(push_constant, std430) uniform Push { LbvhPush push; };

#include "lbvh_common.glsl"

void main() {
  int bits = int(push.morton_bits / 3u);
  for (int a = 0; a < 3; ++a) {
    float lo = ordered_to_float(bounds.centroid_lo_bits[a]);
    float hi = ordered_to_float(bounds.centroid_hi_bits[a]);
    bounds.centroid_lo[a] = lo;
    bounds.scale[a] = push.count > 0u ? exact_pow2_div(bits, hi - lo) : 0.0;
  }
}
