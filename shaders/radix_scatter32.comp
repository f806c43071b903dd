#version 460
// Radix sort downsweep (see lib/radix_scatter.glsl): 32
#extension GL_GOOGLE_include_directive : require

#include "radix_scatter.glsl"
