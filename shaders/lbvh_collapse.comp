#version 460
// Leaf collapse, the large arrays bound (lib/lbvh_collapse.glsl).
#extension GL_GOOGLE_include_directive : require
#include "lbvh_collapse.glsl"
