#version 460
// Radix sort downsweep, 32-bit keys (see lib/radix_scatter.glsl).
#extension GL_GOOGLE_include_directive : require
#include "radix_scatter.glsl"
