#version 460
// LBVH single pass, the large arrays through device addresses (lib/lbvh_single_pass.glsl).
#extension GL_GOOGLE_include_directive : require
#define LBVH_DEVICE_ADDRESSES
#include "lbvh_single_pass.glsl"
