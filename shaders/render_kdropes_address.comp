#version 460
// The render pass over the kdropes structure, nodes and triangles read through
// device addresses (render_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define STRUCTURE_KDROPES
#define BVH_DEVICE_ADDRESSES
#include "render_main.glsl"
