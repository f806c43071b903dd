#version 460
// The render pass over the octree structure; its features are specialization
// constants (render_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define STRUCTURE_OCTREE
#include "render_main.glsl"
