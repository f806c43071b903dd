#version 460
// The render pass; its features are specialization constants (render_main.glsl).
#extension GL_GOOGLE_include_directive : require
#include "render_main.glsl"
