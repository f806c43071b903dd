#version 460
// The trace pass over the binary BVH, nodes and triangles read through
// device addresses (lib/trace_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define BVH_DEVICE_ADDRESSES
#include "trace_main.glsl"
