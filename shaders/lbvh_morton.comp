#version 460
// LBVH pass 2, the triangles bound (lib/lbvh_morton.glsl).
#extension GL_GOOGLE_include_directive : require
#include "lbvh_morton.glsl"
