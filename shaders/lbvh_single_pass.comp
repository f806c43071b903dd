#version 460
// LBVH single pass, the large arrays bound (lib/lbvh_single_pass.glsl).
#extension GL_GOOGLE_include_directive : require
#include "lbvh_single_pass.glsl"
