#version 460
// LBVH pass 4, the nodes through their device address (lib/lbvh_karras.glsl).
#extension GL_GOOGLE_include_directive : require
#define LBVH_DEVICE_ADDRESSES
#include "lbvh_karras.glsl"
