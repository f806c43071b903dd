#version 460
// The render pass over the 4-wide BVH; its features are specialization
// constants (render_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define BVH_WIDTH 4
#include "render_main.glsl"
