#version 460
// The GPU wide encoder for the 4-wide layout (lib/wide_encode.glsl).
#extension GL_GOOGLE_include_directive : require
#define BVH_WIDTH 4
#include "wide_encode.glsl"
