#version 460
// The trace pass over the 4-wide BVH, nodes and triangles read through
// device addresses (lib/trace_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define BVH_WIDTH 4
#define BVH_DEVICE_ADDRESSES
#include "trace_main.glsl"
