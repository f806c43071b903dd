#version 460
// Radix sort upsweep, 64-bit keys {lo, hi} (see lib/radix_hist.glsl).
#extension GL_GOOGLE_include_directive : require
#define RADIX_KEY64
#include "radix_hist.glsl"
