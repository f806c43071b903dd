#version 460
// The render pass over the 8-wide BVH, nodes and triangles read through
// device addresses; its features are specialization constants (render_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define BVH_WIDTH 8
#define BVH_DEVICE_ADDRESSES
#include "render_main.glsl"
