#version 460
// The trace pass over the kdropes structure (lib/trace_structure_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define STRUCTURE_KDROPES
#include "trace_structure_main.glsl"
