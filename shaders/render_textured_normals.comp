#version 460
// The render pass, variant: vertex normals yes, base colour textures yes.
#extension GL_GOOGLE_include_directive : require
#define HAS_NORMALS 1
#define HAS_TEXTURES 1
#include "render_main.glsl"
