#version 460
// The trace pass over the grid structure, nodes and triangles read through
// device addresses (lib/trace_structure_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define STRUCTURE_GRID
#define BVH_DEVICE_ADDRESSES
#include "trace_structure_main.glsl"
