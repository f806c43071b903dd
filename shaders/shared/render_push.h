// Parameters, features and records of the renderer (the wavefront stages:
// wavefront.h, docs/architecture.md). std430; the accumulation and AOV
// targets are storage images (RenderTarget, host/gpu/render_target.hpp). The
// camera is a pinhole: the ray through image position (px, py) (pixels,
// from the top left corner) is
//   origin + t * (forward + sx * right + sy * up),
//   sx = 2 px / width - 1, sy = 1 - 2 py / height.
// A RenderTile (what RenderPass::record renders: samples [sample_begin,
// sample_begin + sample_count) of every pixel of the tile, image pixels
// tile_first .. tile_first + tile_pixels - 1, row-major) adds them to the
// pixels' sums in the accumulation image; see docs/rendering.md.
#ifndef VKRT_RENDER_PUSH_H
#define VKRT_RENDER_PUSH_H
#include "glsl_cpp.h"
#include "environment.h"
#include "light_sampling.h"
#include "trace_push.h"
VKRT_NAMESPACE_BEGIN

// The shading kernel's specialization constant (wf_shade.comp), and its
// feature bits. A scene compiles in only what it has
// (render/shading_data.hpp decides), so that a scene without textures,
// normal maps, vertex colours, alpha or emission pays nothing for them.
// The integrator and the view mode are parameters (RenderParams): changing
// them compiles nothing.
VKRT_CONST(uint, RENDER_SPEC_FEATURES, 1u);
VKRT_CONST(uint, RENDER_FEATURE_NORMALS, 1u);      // vertex normals
VKRT_CONST(uint, RENDER_FEATURE_TEXTURES, 2u);     // textures and texture coordinates
VKRT_CONST(uint, RENDER_FEATURE_NORMAL_MAPS, 4u);  // tangents and normal maps
VKRT_CONST(uint, RENDER_FEATURE_COLORS, 8u);       // COLOR_0
VKRT_CONST(uint, RENDER_FEATURE_ALPHA, 16u);       // MASK or BLEND materials: the trace kernels' alpha test
VKRT_CONST(uint, RENDER_FEATURE_EMISSION, 32u);    // emissive materials
VKRT_CONST(uint, RENDER_FEATURE_PUNCTUAL, 64u);    // punctual lights (the file's, or the default light)
VKRT_CONST(uint, RENDER_FEATURE_AREA_LIGHTS, 128u);  // emissive triangles sampled by next-event estimation
VKRT_CONST(uint, RENDER_FEATURE_ENVIRONMENT, 256u);  // an environment (map or constant sky) that lights the scene
VKRT_CONST(uint, RENDER_FEATURE_DEFAULT_LIGHT, 512u);  // the file has no light: the default light (default_light)
// Two levels (gpu/two_level_accel.hpp): a hit names an instance and its
// mesh's triangle; the attributes are the meshes' (scene/instances.hpp
// MeshAttributes) in their own space, moved by the instance's transform.
VKRT_CONST(uint, RENDER_FEATURE_INSTANCES, 1024u);

// The integrators (render/integrators in docs/rendering.md): `direct`
// gathers emission, every punctual light, one emissive-triangle sample and
// one environment sample (both with MIS against one BSDF sample) at the
// camera ray's hit; `path` continues with BSDF-sampled bounces, doing the
// same at every hit, Russian roulette after rr_depth bounces.
VKRT_CONST(uint, INTEGRATOR_DIRECT, 0u);
VKRT_CONST(uint, INTEGRATOR_PATH, 1u);
// Sample dimension pairs per bounce (sample_point's `dim`): pair 0 places
// the camera sample; bounce b uses 1 + b * (RENDER_DIMS_PER_BOUNCE + ao) + j:
// j = 0 the BSDF direction, 1 (lobe choice, Russian roulette), 2 the
// emissive triangle's slot, 3 the point on it, 4 the environment direction,
// 5 + i the i-th ambient-occlusion ray of the default light's ambient term.
VKRT_CONST(uint, RENDER_DIMS_PER_BOUNCE, 5u);
// The thin lens's point (camera.h), with a lens only: a pair of its own,
// beyond every bounce's, so that a lens changes no other sample.
VKRT_CONST(uint, RENDER_DIM_LENS, 0xFFFFFFF0u);

// What a sample's value is (RenderParams::view_mode). The colour modes
// accumulate a linear colour; the scalar modes accumulate (value, 1 if the
// camera ray hit, 0), which the display pass maps through a colour scale.
// Every mode but VIEW_SHADED traces the camera ray only.
VKRT_CONST(uint, VIEW_SHADED, 0u);          // the shaded image (lights, shadows, AO)
VKRT_CONST(uint, VIEW_BASE_COLOUR, 1u);     // material base colour x texture, unlit
VKRT_CONST(uint, VIEW_NORMALS, 2u);         // facing shading normal, displayed as n * 0.5 + 0.5
VKRT_CONST(uint, VIEW_PRIMITIVE, 3u);       // a colour hashed from the primitive id
VKRT_CONST(uint, VIEW_DEPTH, 4u);           // scalar: hit distance t
VKRT_CONST(uint, VIEW_HEAT_NODES, 5u);      // scalar: BVH nodes visited by the camera ray
VKRT_CONST(uint, VIEW_HEAT_TRIANGLES, 6u);  // scalar: triangles tested by the camera ray
VKRT_CONST(uint, VIEW_BVH_DEPTH, 7u);       // scalar: depth of the BVH node whose leaf gave the hit (root = 1)
VKRT_CONST(uint, VIEW_MODE_COUNT, 8u);

// Per pixel: the sums of the samples rendered so far (the accumulation
// image's texel, as the host reads it back).
struct AccumPixel {
  vec4 weighted;  // rgb = sum of w * value, w = sum of w
};

// Per pixel: what the ray through the pixel centre saw (written by the
// wave with sample_begin == 0 into the AOV images; this is the host's view
// of them, and the record wf_shade leaves for wf_accumulate).
struct AovPixel {
  vec4 normal;  // xyz = facing shading normal (0 on a miss), w = uintBitsToFloat(nodes visited)
  float depth;  // t of the hit: distance along `forward` (+inf on a miss)
  uint prim;    // HIT_NONE on a miss
  float u;
  float v;
  vec4 albedo;  // rgb = the surface's base colour (factor x texture x COLOR_0; 0 on a miss), a = 1
};

// Counters over the whole render, 64-bit as lo/hi pairs. The first eight
// words are a TraceStats (trace_push.h): the trace stages add the rays'
// traversal counters there.
struct RenderStats {
  uint stack_overflows;  // TraceStats
  uint nodes_lo, nodes_hi;
  uint tris_lo, tris_hi;
  uint trace_pad0, trace_pad1, trace_pad2;
  uint primary_lo, primary_hi;
  uint shadow_lo, shadow_hi;
  uint ao_lo, ao_hi;
  uint bounce_lo, bounce_hi;  // continuation rays after the camera ray (BSDF samples)
  uint max_count;  // heat views: the most nodes (or triangles) a camera ray needed
  uint pad0, pad1, pad2;
};

// What stays fixed during a render (a one-element storage buffer).
struct RenderParams {
  vec4 origin;      // xyz camera position
  vec4 forward;     // xyz unit view direction
  vec4 right;       // xyz = unit right * tan(yfov / 2) * aspect; w = lens_radius / |xyz| (0: a pinhole)
  vec4 up;          // xyz = unit up * tan(yfov / 2); w = lens_radius / |xyz|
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
  uint write_aov;     // 1: the wave with sample_begin == 0 writes the AOV images
  uint view_mode;     // VIEW_*
  float cone_spread;  // texture level of detail: the camera cone's width per unit distance (one pixel's angle)
  uint integrator;    // INTEGRATOR_* (also the pipeline's specialization)
  uint max_bounces;   // path: BSDF bounces after the camera ray (direct: 1)
  uint rr_depth;      // path: Russian roulette from this bounce on
  uint light_count;   // punctual lights
  uint default_light; // 1: the file has no light; light 0 is the default directional light and, for direct,
                      // an ambient term lights the base colour (light_dir.w, with ao and occlusion)
  uint env_visible;   // 1: camera rays that miss see the environment; 0: the background colour
  float focus_distance;  // the thin lens: the depth along forward that is sharp (with right.w > 0)
  vec4 env_scale;     // rgb: the environment's radiance multiplier; w unused
  GpuLightDistribution emitters;  // emissive triangles (light_sampling.h)
  GpuEnvironment environment;     // environment.h
  // The shading kernel's address variant (wf_shade_address) reads the
  // structure's triangles through this device address (lo, hi), as its
  // trace kernel does; RenderPass::record_params fills it.
  uvec2 triangles_address;
  uvec2 pad1;
};

// What RenderPass::record renders: samples [sample_begin, + sample_count)
// of the pixels [tile_first, + tile_pixels) (row-major image indices).
struct RenderTile {
  uint tile_first;    // first pixel (row-major image index) of the tile
  uint tile_pixels;   // pixels in the tile
  uint sample_begin;  // first sample index
  uint sample_count;  // samples per pixel
};

VKRT_NAMESPACE_END
#endif
