#version 460
// The trace pass over the 8-wide BVH (lib/trace_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define BVH_WIDTH 8
#include "trace_main.glsl"
