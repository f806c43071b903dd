#version 460
// The trace pass over the octree structure (lib/trace_structure_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define STRUCTURE_OCTREE
#include "trace_structure_main.glsl"
