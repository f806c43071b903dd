#version 460
// The trace pass over the 4-wide BVH (lib/trace_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define BVH_WIDTH 4
#include "trace_main.glsl"
