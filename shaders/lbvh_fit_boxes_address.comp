#version 460
// LBVH pass 5, the large arrays through device addresses (lib/lbvh_fit_boxes.glsl).
#extension GL_GOOGLE_include_directive : require
#define LBVH_DEVICE_ADDRESSES
#include "lbvh_fit_boxes.glsl"
