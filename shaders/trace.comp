#version 460
// The trace pass over the binary BVH (lib/trace_main.glsl).
#extension GL_GOOGLE_include_directive : require
#include "trace_main.glsl"
