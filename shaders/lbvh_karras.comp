#version 460
// LBVH pass 4, the nodes bound (lib/lbvh_karras.glsl).
#extension GL_GOOGLE_include_directive : require
#include "lbvh_karras.glsl"
