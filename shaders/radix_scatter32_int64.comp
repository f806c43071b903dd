#version 460
// Radix sort downsweep (see lib/radix_scatter.glsl): 32_int64
#extension GL_GOOGLE_include_directive : require
#define RADIX_INT64
#include "radix_scatter.glsl"
