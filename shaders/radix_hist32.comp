#version 460
// Radix sort upsweep, 32-bit keys (see lib/radix_hist.glsl).
#extension GL_GOOGLE_include_directive : require
#include "radix_hist.glsl"
