#version 460
// The render pass over the 8-wide BVH; its features are specialization
// constants (render_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define BVH_WIDTH 8
#include "render_main.glsl"
