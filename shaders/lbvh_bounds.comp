#version 460
// LBVH pass 1a, the triangles bound (lib/lbvh_bounds.glsl).
#extension GL_GOOGLE_include_directive : require
#include "lbvh_bounds.glsl"
