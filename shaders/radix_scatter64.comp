#version 460
// Radix sort downsweep (see lib/radix_scatter.glsl): 64
#extension GL_GOOGLE_include_directive : require
#define RADIX_KEY64
#include "radix_scatter.glsl"
