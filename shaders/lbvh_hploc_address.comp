#version 460
// H-PLOC, the large arrays through device addresses (lib/lbvh_hploc.glsl).
#extension GL_GOOGLE_include_directive : require
#define LBVH_DEVICE_ADDRESSES
#include "lbvh_hploc.glsl"
