// Parameters, push constants, bindings and records of the render pass
// (render.comp and its variants). std430. The camera is a pinhole: the ray through image
// position (px, py) (pixels, from the top left corner) is
//   origin + t * (forward + sx * right + sy * up),
//   sx = 2 px / width - 1, sy = 1 - 2 py / height.
// One dispatch renders samples [sample_begin, sample_begin + sample_count) of
// every pixel of the tile (image pixels tile_first .. tile_first +
// tile_pixels - 1, row-major) and adds them to the tile's accumulation
// buffer; see docs/rendering.md.
#ifndef VKRT_RENDER_PUSH_H
#define VKRT_RENDER_PUSH_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

// Bindings of every variant; the optional ones follow, only in the variants
// that need them (render_normals, render_textured, render_textured_normals).
VKRT_CONST(uint, RENDER_BINDING_NODES, 0u);
VKRT_CONST(uint, RENDER_BINDING_TRIANGLES, 1u);
VKRT_CONST(uint, RENDER_BINDING_MATERIAL_IDS, 2u);
VKRT_CONST(uint, RENDER_BINDING_MATERIALS, 3u);
VKRT_CONST(uint, RENDER_BINDING_ACCUM, 4u);
VKRT_CONST(uint, RENDER_BINDING_AOV, 5u);
VKRT_CONST(uint, RENDER_BINDING_STATS, 6u);
VKRT_CONST(uint, RENDER_BINDING_PARAMS, 7u);
VKRT_CONST(uint, RENDER_BASE_BINDINGS, 8u);
// + normals (vec4 x3 per primitive) when the scene has vertex normals, then
// texcoords (vec4 x2 per primitive), textures (GpuTexture[]) and texels (uint[]).
VKRT_CONST(uint, RENDER_WORKGROUP_SIZE, 64u);

struct GpuMaterial {
  vec4 base_color;   // linear RGBA factor
  int texture_index; // index into the textures, or -1
  uint pad0;
  uint pad1;
  uint pad2;
};

// Per pixel of the tile: the colour sums of the samples rendered so far.
struct AccumPixel {
  vec4 weighted;  // rgb = sum of w * colour, w = sum of w
};

// Per pixel: what the ray through the pixel centre saw (written by the
// dispatch with sample_begin == 0).
struct AovPixel {
  vec4 normal;  // xyz = facing shading normal (0 on a miss), w = uintBitsToFloat(nodes visited)
  float depth;  // t of the hit: distance along `forward` (+inf on a miss)
  uint prim;    // HIT_NONE on a miss
  float u;
  float v;
};

// Counters over the whole render, 64-bit as lo/hi pairs.
struct RenderStats {
  uint primary_lo, primary_hi;
  uint shadow_lo, shadow_hi;
  uint ao_lo, ao_hi;
  uint nodes_lo, nodes_hi;
  uint tris_lo, tris_hi;
  uint stack_overflows;
  uint pad;
};

// What stays fixed during a render (a one-element storage buffer).
struct RenderParams {
  vec4 origin;      // xyz camera position
  vec4 forward;     // xyz unit view direction
  vec4 right;       // xyz = unit right * tan(yfov / 2) * aspect
  vec4 up;          // xyz = unit up * tan(yfov / 2)
  vec4 light_dir;   // xyz = unit direction towards the light, w = ambient term
  vec4 background;  // rgb, linear: the sky seen by rays that miss
  uint width;
  uint height;
  uint node_count;
  uint seed;
  uint spp;           // samples per pixel of the whole render
  uint sampler_kind;  // SAMPLER_* (sampling.h)
  uint filter_kind;   // FILTER_* (filter.h)
  uint ao_samples;    // ambient occlusion rays per sample (0: ao = 1)
  float ao_distance;  // their length
  uint shadows;       // 0: no shadow rays (lit = 1)
  uint write_aov;     // 1: the dispatch with sample_begin == 0 writes `aov`
  uint pad1;
};

// What changes per dispatch (push constants).
struct RenderPush {
  uint tile_first;    // first pixel (row-major image index) of the tile
  uint tile_pixels;   // pixels in the tile
  uint sample_begin;  // first sample index of this dispatch
  uint sample_count;  // samples per pixel of this dispatch
};

VKRT_NAMESPACE_END
#endif
