#version 460
// The render pass over the binary BVH, nodes and triangles read through
// device addresses; its features are specialization constants (render_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define BVH_DEVICE_ADDRESSES
#include "render_main.glsl"
