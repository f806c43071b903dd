#version 460
// The render pass over the octree structure, nodes and triangles read through
// device addresses (render_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define STRUCTURE_OCTREE
#define BVH_DEVICE_ADDRESSES
#include "render_main.glsl"
