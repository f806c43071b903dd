#version 460
// LBVH pass 2, the triangles through their device address (lib/lbvh_morton.glsl).
#extension GL_GOOGLE_include_directive : require
#define LBVH_DEVICE_ADDRESSES
#include "lbvh_morton.glsl"
