// Push constants, bindings and material record of the render pass
// (render.comp). std430; the camera is a pinhole: the ray through pixel
// (x, y) is origin + t * (forward + sx * right + sy * up), sx, sy in [-1, 1].
#ifndef VKRT_RENDER_PUSH_H
#define VKRT_RENDER_PUSH_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, RENDER_BINDING_NODES, 0u);
VKRT_CONST(uint, RENDER_BINDING_TRIANGLES, 1u);
VKRT_CONST(uint, RENDER_BINDING_MATERIAL_IDS, 2u);
VKRT_CONST(uint, RENDER_BINDING_MATERIALS, 3u);
VKRT_CONST(uint, RENDER_BINDING_COLOR, 4u);
VKRT_CONST(uint, RENDER_BINDING_HITS, 5u);
VKRT_CONST(uint, RENDER_BINDING_STATS, 6u);
VKRT_CONST(uint, RENDER_WORKGROUP_SIZE, 64u);

struct GpuMaterial {
  vec4 base_color;  // linear RGBA factor
};

struct RenderPush {
  vec4 origin;      // xyz camera position
  vec4 forward;     // xyz unit view direction
  vec4 right;       // xyz = unit right * tan(yfov / 2) * aspect
  vec4 up;          // xyz = unit up * tan(yfov / 2)
  vec4 light_dir;   // xyz = unit direction towards the light, w = ambient term
  vec4 background;  // rgb, linear
  uint width;
  uint height;
  uint node_count;
  uint pad;
};

VKRT_NAMESPACE_END
#endif
