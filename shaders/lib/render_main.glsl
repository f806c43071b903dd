// The render pass: supersampled, shaded primary rays with hard shadows and
// optional ambient occlusion, accumulated per pixel (weighted by the
// reconstruction filter) over dispatches in the accumulation image. One
// invocation per pixel of the tile; it renders samples [sample_begin,
// sample_begin + sample_count) in order and adds each to the pixel's sums,
// so the result does not depend on how the samples are split into
// dispatches or in which order the tiles come (the headless render goes
// tile by tile, the viewer sample by sample). Shading:
// shaders/shared/shading.h; view modes other than shaded: render_push.h.
// One pipeline for every scene: the features a scene has are
// specialization constants (render_push.h RENDER_FEATURE_*), so the code of
// the others compiles away; their bindings are placeholders.
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "render_push.h"
#include "bvh_node.h"
#include "triangle.h"
#include "ray.h"
#include "camera.h"
#include "sampling.h"
#include "filter.h"
#include "shading.h"
#include "material.h"
#include "lights.h"
#include "bsdf.h"

layout(local_size_x = RENDER_WORKGROUP_SIZE) in;

// render_address*.comp: nodes and triangles through device addresses (in RenderParams).
#define BVH_NODES_ADDRESS params.nodes_address
#define BVH_TRIANGLES_ADDRESS params.triangles_address
#define BVH_NODES_BINDING RENDER_BINDING_NODES
#define BVH_TRIANGLES_BINDING RENDER_BINDING_TRIANGLES
#include "structure_nodes.glsl"  // render_<structure>*.comp: another structure's nodes
#include "bvh_buffers.glsl"
layout(std430, binding = RENDER_BINDING_MATERIAL_IDS) readonly buffer MaterialIds { uint material_ids[]; };
layout(std430, binding = RENDER_BINDING_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(binding = RENDER_BINDING_ACCUM, rgba32f) uniform image2D accum;
layout(binding = RENDER_BINDING_AOV_HIT, rgba32ui) uniform writeonly uimage2D aov_hit;
layout(binding = RENDER_BINDING_AOV_NORMAL, rgba32ui) uniform writeonly uimage2D aov_normal;
layout(binding = RENDER_BINDING_AOV_ALBEDO, rgba32f) uniform writeonly image2D aov_albedo;
layout(std430, binding = RENDER_BINDING_STATS) buffer Stats { RenderStats stats; };
layout(std430, binding = RENDER_BINDING_PARAMS) readonly buffer Params { RenderParams params; };
layout(std430, binding = RENDER_BINDING_NORMALS) readonly buffer Normals { vec4 normals[]; };
layout(std430, binding = RENDER_BINDING_TANGENTS) readonly buffer Tangents { vec4 tangents[]; };
layout(std430, binding = RENDER_BINDING_TEXCOORDS) readonly buffer Texcoords { vec4 texcoords[]; };
layout(std430, binding = RENDER_BINDING_COLORS) readonly buffer Colors { vec4 colors[]; };
layout(std430, binding = RENDER_BINDING_TEXTURES) readonly buffer Textures { GpuTexture textures[]; };
layout(std430, binding = RENDER_BINDING_TEXELS) readonly buffer Texels { uint texels[]; };
layout(std430, binding = RENDER_BINDING_LIGHTS) readonly buffer Lights { GpuLight lights[]; };
layout(std430, binding = RENDER_BINDING_EMITTERS) readonly buffer Emitters { GpuTriangle emitters[]; };
layout(std430, binding = RENDER_BINDING_EMITTER_TABLE) readonly buffer EmitterTable { LightAliasEntry emitter_table[]; };
layout(std430, binding = RENDER_BINDING_ENV_TEXELS) readonly buffer EnvTexels { vec4 env_texels[]; };
layout(std430, binding = RENDER_BINDING_ENV_MARGINAL) readonly buffer EnvMarginal { float env_marginal[]; };
layout(std430, binding = RENDER_BINDING_ENV_CONDITIONAL) readonly buffer EnvConditional { float env_conditional[]; };
#define VKRT_ENV_MARGINAL(i) env_marginal[i]
#define VKRT_ENV_CONDITIONAL(i) env_conditional[i]
#include "environment.h"
layout(push_constant, std430) uniform Push { RenderPush push; };

layout(constant_id = RENDER_SPEC_TRACK_DEPTH) const bool TRACK_HIT_DEPTH = false;
layout(constant_id = RENDER_SPEC_FEATURES) const uint FEATURES = 0u;
layout(constant_id = RENDER_SPEC_INTEGRATOR) const uint INTEGRATOR = INTEGRATOR_DIRECT;
const bool HAS_NORMALS = (FEATURES & RENDER_FEATURE_NORMALS) != 0u;
const bool HAS_TEXTURES = (FEATURES & RENDER_FEATURE_TEXTURES) != 0u;
const bool HAS_NORMAL_MAPS = (FEATURES & RENDER_FEATURE_NORMAL_MAPS) != 0u;
const bool HAS_COLORS = (FEATURES & RENDER_FEATURE_COLORS) != 0u;
const bool HAS_ALPHA = (FEATURES & RENDER_FEATURE_ALPHA) != 0u;
const bool HAS_EMISSION = (FEATURES & RENDER_FEATURE_EMISSION) != 0u;
const bool HAS_PUNCTUAL = (FEATURES & RENDER_FEATURE_PUNCTUAL) != 0u;
const bool HAS_AREA_LIGHTS = (FEATURES & RENDER_FEATURE_AREA_LIGHTS) != 0u;
const bool HAS_ENVIRONMENT = (FEATURES & RENDER_FEATURE_ENVIRONMENT) != 0u;
const bool HAS_DEFAULT_LIGHT = (FEATURES & RENDER_FEATURE_DEFAULT_LIGHT) != 0u;
#define TRAVERSE_TRACK_DEPTH TRACK_HIT_DEPTH
#define TRAVERSE_ALPHA_TEST HAS_ALPHA

#include "common.glsl"
#if defined(STRUCTURE_CELLS)
#define STRUCTURE_TRIANGLE_COUNT params.node_count
#define STRUCTURE_LO params.structure_lo.xyz
#define STRUCTURE_HI params.structure_hi.xyz
#define GRID_LO params.structure_lo.xyz
#define GRID_HI params.structure_hi.xyz
#define GRID_CELL_SIZE params.structure_cell_size.xyz
#define GRID_RES params.structure_res.xyz
#include "structure_traverse.glsl"
#elif defined(BVH_WIDTH)
#include "traverse_wide.glsl"
#else
#include "traverse.glsl"
#endif
#include "atomic_add64.glsl"
#include "surface.glsl"

// Per-invocation counters, added to `stats` once at the end.
uint g_nodes = 0u, g_tris = 0u, g_shadow = 0u, g_ao = 0u, g_bounce = 0u, g_overflows = 0u, g_max_count = 0u;

TraversalResult trace_counted(Ray ray, bool any_hit, uint alpha_seed) {
  TraversalResult r = traverse(ray, params.node_count, any_hit, alpha_seed);
  g_nodes += r.nodes_visited;
  g_tris += r.tris_tested;
  g_overflows += r.stack_overflow ? 1u : 0u;
  return r;
}

Ray camera_ray(vec2 pos) {
  vec3 dir = camera_direction(params.forward.xyz, params.right.xyz, params.up.xyz, params.width, params.height, pos);
  return Ray(vec4(params.origin.xyz, 0.0), vec4(dir, 1.0 / 0.0));
}

#include "integrator.glsl"

// The value one camera sample adds in the inspection modes: a linear
// colour, or (scalar, 1 if hit, 0) for the modes the colour scale shows.
vec3 inspection_value(Ray ray, uint seed) {
  TraversalResult r = trace_counted(ray, false, seed);
  bool hit = r.hit.prim != HIT_NONE;
  uint mode = params.view_mode;
  if (mode == VIEW_HEAT_NODES || mode == VIEW_HEAT_TRIANGLES) {
    uint count = mode == VIEW_HEAT_NODES ? r.nodes_visited : r.tris_tested;
    g_max_count = max(g_max_count, count);
    return vec3(float(count), 1.0, 0.0);
  }
  if (!hit) return (mode == VIEW_DEPTH || mode == VIEW_BVH_DEPTH) ? vec3(0.0) : params.background.rgb;
  if (mode == VIEW_DEPTH) return vec3(r.hit.t, 1.0, 0.0);
  if (mode == VIEW_BVH_DEPTH) return vec3(float(r.hit_depth), 1.0, 0.0);
  if (mode == VIEW_PRIMITIVE) return primitive_colour(r.hit.prim);
  GpuTriangle tri = triangles[r.leaf_slot];
  vec3 ng = facing_geometric_normal(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, ray.dir_tmax.xyz);
  Surface s = surface_at(r.hit.prim, tri, r.hit.u, r.hit.v, ng, ray.dir_tmax.xyz,
                         r.hit.t * length(ray.dir_tmax.xyz) * params.cone_spread);
  if (mode == VIEW_NORMALS) {
    // Displayed as n * 0.5 + 0.5: decoded here so that the display's sRGB
    // encoding gives those values back.
    vec3 n = s.ns * 0.5 + 0.5;
    return vec3(srgb_to_linear(n.x), srgb_to_linear(n.y), srgb_to_linear(n.z));
  }
  return s.base.rgb;  // VIEW_BASE_COLOUR
}

vec3 sample_value(Ray ray, uvec2 pixel, uint k) {
  return params.view_mode == VIEW_SHADED ? integrate(ray, pixel, k) : inspection_value(ray, sample_seed(pixel, k));
}

// The pixel-centre ray's depth, normal, primitive and nodes visited, into
// the two AOV images.
void write_centre_aov(uvec2 pixel) {
  Ray ray = camera_ray(vec2(pixel) + 0.5);
  TraversalResult r = traverse(ray, params.node_count, false, sample_seed(pixel, 0xFFFFFFFFu));
  vec3 normal = vec3(0.0), albedo = vec3(0.0);
  if (r.hit.prim != HIT_NONE) {
    GpuTriangle tri = triangles[r.leaf_slot];
    vec3 ng = facing_geometric_normal(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, ray.dir_tmax.xyz);
    Surface s = surface_at(r.hit.prim, tri, r.hit.u, r.hit.v, ng, ray.dir_tmax.xyz,
                           r.hit.t * length(ray.dir_tmax.xyz) * params.cone_spread);
    normal = s.ns;
    albedo = s.base.rgb;
  }
  imageStore(aov_albedo, ivec2(pixel), vec4(albedo, 1.0));
  imageStore(aov_hit, ivec2(pixel),
             uvec4(floatBitsToUint(r.hit.t), r.hit.prim, floatBitsToUint(r.hit.u), floatBitsToUint(r.hit.v)));
  imageStore(aov_normal, ivec2(pixel), uvec4(floatBitsToUint(normal), r.nodes_visited));
}

void record_stats(uint primary) {
  uint p = subgroupAdd(primary), s = subgroupAdd(g_shadow), a = subgroupAdd(g_ao);
  uint n = subgroupAdd(g_nodes), t = subgroupAdd(g_tris), o = subgroupAdd(g_overflows);
  uint m = subgroupMax(g_max_count), b = subgroupAdd(g_bounce);
  if (subgroupElect()) {
    ADD64(stats.primary_lo, stats.primary_hi, p);
    ADD64(stats.shadow_lo, stats.shadow_hi, s);
    ADD64(stats.bounce_lo, stats.bounce_hi, b);
    ADD64(stats.ao_lo, stats.ao_hi, a);
    ADD64(stats.nodes_lo, stats.nodes_hi, n);
    ADD64(stats.tris_lo, stats.tris_hi, t);
    if (o != 0u) atomicAdd(stats.stack_overflows, o);
    if (m != 0u) atomicMax(stats.max_count, m);
  }
}

void main() {
  uint local = linear_invocation_id();
  bool in_range = local < push.tile_pixels;
  if (in_range) {
    uint index = push.tile_first + local;
    uvec2 pixel = uvec2(index % params.width, index / params.width);
    precise vec4 sums = push.sample_begin == 0u ? vec4(0.0) : imageLoad(accum, ivec2(pixel));
    for (uint s = 0u; s < push.sample_count; ++s) {
      uint k = push.sample_begin + s;
      vec2 offset = filter_offset(params.filter_kind, sample_point(params.sampler_kind, params.seed, pixel, k, params.spp, 0u));
      float w = filter_weight(params.filter_kind, offset);
      vec3 c = sample_value(camera_ray(vec2(pixel) + 0.5 + offset), pixel, k);
      sums += vec4(w * c, w);
    }
    imageStore(accum, ivec2(pixel), sums);
    if (push.sample_begin == 0u && params.write_aov != 0u) write_centre_aov(pixel);
  }
  record_stats(in_range ? push.sample_count : 0u);
}
