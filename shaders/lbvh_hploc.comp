#version 460
// H-PLOC, the large arrays bound (lib/lbvh_hploc.glsl).
#extension GL_GOOGLE_include_directive : require
#include "lbvh_hploc.glsl"
