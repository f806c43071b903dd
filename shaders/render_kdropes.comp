#version 460
// The render pass over the kdropes structure; its features are specialization
// constants (render_main.glsl).
#extension GL_GOOGLE_include_directive : require
#define STRUCTURE_KDROPES
#include "render_main.glsl"
