#version 460
// The render pass, variant: vertex normals yes, base colour textures no.
#extension GL_GOOGLE_include_directive : require
#define HAS_NORMALS 1
#define HAS_TEXTURES 0
#include "render_main.glsl"
