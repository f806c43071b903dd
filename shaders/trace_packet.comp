#version 460
// The trace pass over the binary BVH in subgroup packets (lib/trace_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define TRACE_PACKETS
#include "trace_main.glsl"
