#version 460
// Leaf collapse, the large arrays through device addresses (lib/lbvh_collapse.glsl).
#extension GL_GOOGLE_include_directive : require
#define LBVH_DEVICE_ADDRESSES
#include "lbvh_collapse.glsl"
