#version 460
// LBVH pass 5, the large arrays bound (lib/lbvh_fit_boxes.glsl).
#extension GL_GOOGLE_include_directive : require
#include "lbvh_fit_boxes.glsl"
