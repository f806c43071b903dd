#version 460
// Radix sort downsweep, 64-bit keys {lo, hi} (see lib/radix_scatter.glsl).
#extension GL_GOOGLE_include_directive : require
#define RADIX_KEY64
#include "radix_scatter.glsl"
