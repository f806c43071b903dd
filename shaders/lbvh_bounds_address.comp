#version 460
// LBVH pass 1a, the triangles through their device address (lib/lbvh_bounds.glsl).
#extension GL_GOOGLE_include_directive : require
#define LBVH_DEVICE_ADDRESSES
#include "lbvh_bounds.glsl"
