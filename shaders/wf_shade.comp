#version 460
// Wavefront stage 3: shading, no traversal. One invocation per ray of
// queue q whose closest hit the trace kernel found (hits[i], hit_info[i]):
//   - a shaded camera path at bounce `depth` (the integrators of
//     docs/rendering.md, as the CPU mirror render/cpu_render.cpp runs them):
//     the environment or background on a miss; else the surface, its
//     emission (MIS-weighted against the emitter sampling after a bounce),
//     next-event estimation of every light kind (each light sample a shadow
//     ray for the any-hit stage, its light added by wf_resolve if the ray
//     is unoccluded), the BSDF sample that makes the next ray (appended to
//     queue 1 - q) and Russian roulette;
//   - an inspection view's value (base colour, normals, primitive, depth,
//     heat maps, BVH depth), after which the path ends;
//   - a pixel-centre AOV ray's record.
// The scene's features are a specialization constant (render_push.h
// RENDER_FEATURE_*), so the code of the others compiles away; their
// bindings are placeholders. The integrator and view mode are parameters.
// BVH_DEVICE_ADDRESSES reads the structure's triangles by address, as its
// trace kernel does.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#include "wavefront.glsl"
#include "shading.h"
#include "material.h"
#include "lights.h"
#include "bsdf.h"

#define BVH_TRIANGLES_ONLY
#define BVH_TRIANGLES_ADDRESS params.triangles_address
#define BVH_TRIANGLES_BINDING WF_BINDING_TRIANGLES
#include "bvh_buffers.glsl"
layout(std430, binding = WF_BINDING_MATERIAL_IDS) readonly buffer MaterialIds { uint material_ids[]; };
layout(std430, binding = WF_BINDING_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = WF_BINDING_NORMALS) readonly buffer Normals { vec4 normals[]; };
layout(std430, binding = WF_BINDING_TANGENTS) readonly buffer Tangents { vec4 tangents[]; };
layout(std430, binding = WF_BINDING_TEXCOORDS) readonly buffer Texcoords { vec4 texcoords[]; };
layout(std430, binding = WF_BINDING_COLORS) readonly buffer Colors { vec4 colors[]; };
layout(std430, binding = WF_BINDING_TEXTURES) readonly buffer Textures { GpuTexture textures[]; };
layout(std430, binding = WF_BINDING_TEXELS) readonly buffer Texels { uint texels[]; };
layout(std430, binding = WF_BINDING_LIGHTS) readonly buffer Lights { GpuLight lights[]; };
layout(std430, binding = WF_BINDING_EMITTERS) readonly buffer Emitters { GpuTriangle emitters[]; };
layout(std430, binding = WF_BINDING_EMITTER_TABLE) readonly buffer EmitterTable { LightAliasEntry emitter_table[]; };
layout(std430, binding = WF_BINDING_ENV_TEXELS) readonly buffer EnvTexels { vec4 env_texels[]; };
layout(std430, binding = WF_BINDING_ENV_MARGINAL) readonly buffer EnvMarginal { float env_marginal[]; };
layout(std430, binding = WF_BINDING_ENV_CONDITIONAL) readonly buffer EnvConditional { float env_conditional[]; };
#include "instance.h"
layout(std430, binding = WF_BINDING_INSTANCE_SHADING) readonly buffer InstanceShading { GpuInstanceShading instance_shading[]; };
#define VKRT_ENV_MARGINAL(i) env_marginal[i]
#define VKRT_ENV_CONDITIONAL(i) env_conditional[i]
#include "environment.h"

layout(constant_id = RENDER_SPEC_FEATURES) const uint FEATURES = 0u;
const bool HAS_NORMALS = (FEATURES & RENDER_FEATURE_NORMALS) != 0u;
const bool HAS_TEXTURES = (FEATURES & RENDER_FEATURE_TEXTURES) != 0u;
const bool HAS_NORMAL_MAPS = (FEATURES & RENDER_FEATURE_NORMAL_MAPS) != 0u;
const bool HAS_COLORS = (FEATURES & RENDER_FEATURE_COLORS) != 0u;
const bool HAS_EMISSION = (FEATURES & RENDER_FEATURE_EMISSION) != 0u;
const bool HAS_PUNCTUAL = (FEATURES & RENDER_FEATURE_PUNCTUAL) != 0u;
const bool HAS_AREA_LIGHTS = (FEATURES & RENDER_FEATURE_AREA_LIGHTS) != 0u;
const bool HAS_ENVIRONMENT = (FEATURES & RENDER_FEATURE_ENVIRONMENT) != 0u;
const bool HAS_DEFAULT_LIGHT = (FEATURES & RENDER_FEATURE_DEFAULT_LIGHT) != 0u;
const bool HAS_INSTANCES = (FEATURES & RENDER_FEATURE_INSTANCES) != 0u;

// Two levels: the instance of the hit being shaded. Its mesh's normals and
// tangents are in the mesh's space: a normal moves by the inverse
// transpose of the instance's linear part L, a tangent by L with its
// handedness flipped where the instance mirrors, each then made unit (a
// zero one, a mesh without, stays zero), as the glTF loader flattens them.
// (L t stays orthogonal to L^-T n.) A tangent the loader generated (no
// TANGENT in the file) was made in the mesh's space: under a non-uniform
// scale it differs from the flattened scene's, made from the world
// triangle (docs/rendering.md).
GpuInstanceShading g_instance;

vec3 instance_point(vec3 p) {
  return vec3(dot(g_instance.object_to_world[0].xyz, p) + g_instance.object_to_world[0].w,
              dot(g_instance.object_to_world[1].xyz, p) + g_instance.object_to_world[1].w,
              dot(g_instance.object_to_world[2].xyz, p) + g_instance.object_to_world[2].w);
}

vec3 corner_normal(uint c) {
  vec3 n = normals[c].xyz;
  if (!HAS_INSTANCES) return n;
  vec3 w = vec3(dot(g_instance.normal_to_world[0].xyz, n), dot(g_instance.normal_to_world[1].xyz, n),
                dot(g_instance.normal_to_world[2].xyz, n));
  float len = length(w);
  return len > 0.0 ? w / len : vec3(0.0);
}

vec4 corner_tangent(uint c) {
  vec4 t = tangents[c];
  if (!HAS_INSTANCES) return t;
  vec3 w = vec3(dot(g_instance.object_to_world[0].xyz, t.xyz), dot(g_instance.object_to_world[1].xyz, t.xyz),
                dot(g_instance.object_to_world[2].xyz, t.xyz));
  float len = length(w);
  return vec4(len > 0.0 ? w / len : vec3(0.0), g_instance.normal_to_world[0].w != 0.0 ? -t.w : t.w);
}

#include "surface.glsl"

// This invocation's counters, added to `stats` once at the end.
uint g_primary = 0u, g_bounce = 0u, g_shadow = 0u, g_ao = 0u, g_max_count = 0u;

// The path being shaded, the shadow rays it has added so far, and its next ray.
uint g_path = 0u;
uint g_shadow_rays = 0u;
bool g_continues = false;
Ray g_next_ray;
uint g_next_seed = 0u;

// The pick probability of emissive triangle `prim` (power / total), as the
// host built the table from: area x luminance of the emissive factor.
// `prim` here and below is the attribute id (the primitive id in one level).
float emitter_probability(uint prim, float area) {
  float power = area * luminance(materials[material_ids[prim]].emissive.xyz);
  return params.emitters.total_power > 0.0 ? power / params.emitters.total_power : 0.0;
}

// The emission of primitive `prim` at barycentrics b of corner slots c
// (level 0 of its texture).
vec3 emission_at(uint prim, uvec3 c, vec2 b) {
  GpuMaterial m = materials[material_ids[prim]];
  vec3 e = m.emissive.xyz;
  if (HAS_TEXTURES && m.emissive_texture.texture >= 0) {
    vec4 uvs = corner_mix(texcoords[c.x], texcoords[c.y], texcoords[c.z], b.x, b.y);
    e *= sample_texture_level0(m.emissive_texture, uvs.xy, uvs.zw).rgb;
  }
  return e;
}

// Whether a surface of material `m` emits towards direction `to_viewer`
// given its winding normal: single-sided materials emit from the front.
bool emits_towards(GpuMaterial m, vec3 winding_normal, vec3 to_viewer) {
  return m.double_sided != 0u || dot(winding_normal, to_viewer) > 0.0;
}

vec3 env_radiance(vec3 dir) {
  return env_texels[env_texel_index(params.environment, dir)].rgb * params.env_scale.rgb;
}

// A shadow ray from p towards wi, to `distance` (inf: unbounded), that adds
// `light` to the path if nothing occludes it (wf_resolve); its slot in the
// shadow queue comes from an atomic, its place in the path's list (the
// order of the sum) from the order of the calls.
void add_shadow_ray(vec3 p, vec3 wi, float distance, vec3 light, uint seed) {
  uint r = atomicAdd(queues.shadow_count, 1u);
  if (r >= push.shadow_capacity || g_shadow_rays >= push.shadow_stride) {  // impossible by the wave's size
    atomicAdd(queues.dropped, 1u);
    return;
  }
  rays[queue_base(WF_QUEUE_SHADOW) + r] = Ray(vec4(p, 0.0), vec4(wi, distance));
  if (push.seeds != 0u) ray_seeds[queue_base(WF_QUEUE_SHADOW) + r] = seed;
  shadow_light[r] = vec4(light, 0.0);
  shadow_index[g_path * push.shadow_stride + g_shadow_rays] = r;
  g_shadow_rays++;
}

// A light sample's contribution, shadowed: a shadow ray, or (shadows off)
// added at once.
void add_light(inout vec3 radiance, vec3 p, vec3 wi, float distance, vec3 light, uint seed) {
  if (params.shadows == 0u) {
    radiance += light;
    return;
  }
  g_shadow++;
  add_shadow_ray(p, wi, distance, light, seed);
}

// The value one camera sample adds in the inspection modes: a linear
// colour, or (scalar, 1 if hit, 0) for the modes the colour scale shows.
vec3 inspection_value(Hit h, TraceHitInfo info, Surface s) {
  bool hit = h.prim != HIT_NONE;
  uint mode = params.view_mode;
  if (mode == VIEW_HEAT_NODES || mode == VIEW_HEAT_TRIANGLES) {
    uint count = mode == VIEW_HEAT_NODES ? info.nodes_visited : info.tris_tested;
    g_max_count = max(g_max_count, count);
    return vec3(float(count), 1.0, 0.0);
  }
  if (!hit) return (mode == VIEW_DEPTH || mode == VIEW_BVH_DEPTH) ? vec3(0.0) : params.background.rgb;
  if (mode == VIEW_DEPTH) return vec3(h.t, 1.0, 0.0);
  if (mode == VIEW_BVH_DEPTH) return vec3(float(info.depth), 1.0, 0.0);
  if (mode == VIEW_PRIMITIVE) return primitive_colour(h.prim);
  if (mode == VIEW_NORMALS) {
    // Displayed as n * 0.5 + 0.5: decoded here so that the display's sRGB
    // encoding gives those values back.
    vec3 n = s.ns * 0.5 + 0.5;
    return vec3(srgb_to_linear(n.x), srgb_to_linear(n.y), srgb_to_linear(n.z));
  }
  return s.base.rgb;  // VIEW_BASE_COLOUR
}

// A light sample for next-event estimation at p: i < punctual the i-th
// punctual light, then the default light, one emissive triangle picked by
// power (a uniform point on it: u[2], u[3]) and one environment direction
// drawn by its radiance (u[4]). `radiance` is the light's irradiance for a
// delta light (pdf 0), its radiance for the others (pdf per solid angle).
struct LightSample {
  bool valid;
  vec3 wi;        // towards the light, for the BSDF
  vec3 ray_dir;   // the shadow ray's direction and length (the emitter's: short of its triangle)
  float distance;
  vec3 radiance;
  float pdf;
  uint role;      // ray_seed's role of the shadow ray
};

LightSample light_sample(uint i, uint punctual, vec3 p, vec3 ng, vec2 u[RENDER_DIMS_PER_BOUNCE], bool env_lights) {
  LightSample ls;
  ls.valid = false;
  ls.pdf = 0.0;
  ls.distance = 1.0 / 0.0;
  if (i < punctual) {
    LightIncidence li = light_incidence(lights[i], p);
    ls.valid = dot(ng, li.wi) > 0.0 && li.irradiance != vec3(0.0);
    ls.wi = li.wi;
    ls.distance = li.distance;
    ls.radiance = li.irradiance;
    ls.role = 16u + i;
  } else if (i == punctual) {
    // The default light (a file without lights): a directional light of
    // irradiance pi (1 - ambient) towards light_dir, so that a white
    // Lambertian surface facing it reflects 1 - ambient as in vkrt's first
    // renderer.
    if (!HAS_DEFAULT_LIGHT) return ls;
    ls.wi = params.light_dir.xyz;
    ls.valid = dot(ng, ls.wi) > 0.0;
    ls.radiance = vec3(BSDF_PI * (1.0 - params.light_dir.w));
    ls.role = 1u;
  } else if (i == punctual + 1u) {
    if (!HAS_AREA_LIGHTS || params.emitters.count == 0u) return ls;
    LightSlot slot = light_slot(params.emitters.count, u[2]);
    LightPick pick = light_pick(emitter_table[slot.slot], slot);
    GpuTriangle et = emitters[pick.index];
    uint prim = floatBitsToUint(et.v0.w);
    vec3 v0 = et.v0.xyz, v1 = et.v1.xyz, v2 = et.v2.xyz;
    vec2 b = triangle_sample_barycentrics(u[3]);
    vec3 lw = cross(v1 - v0, v2 - v0);
    float area = 0.5 * length(lw);
    vec3 q = triangle_point(v0, v1, v2, b);
    vec3 to_light = q - p;
    float d2 = dot(to_light, to_light);
    ls.wi = to_light / sqrt(d2);
    GpuMaterial lm = materials[material_ids[prim]];
    float cos_light = dot(lw, -ls.wi) / (2.0 * area);
    ls.pdf = pdf_area_to_solid_angle(pick.probability / area, d2, cos_light);
    ls.valid = ls.pdf > 0.0 && dot(ng, ls.wi) > 0.0 && emits_towards(lm, lw, -ls.wi);
    if (!ls.valid) return ls;
    // Stop short of the light: its own triangle must not shadow it.
    vec3 q_off = offset_ray(q, dot(lw, ls.wi) < 0.0 ? normalize(lw) : -normalize(lw));
    vec3 to_q = q_off - p;
    ls.ray_dir = normalize(to_q);
    ls.distance = length(to_q);
    // An instance's emitter that mirrors its mesh has its corners 1 and 2
    // swapped (v1.w = 1: render/lighting_data.hpp).
    ls.radiance = emission_at(prim, corner_slots(prim, et.v1.w != 0.0), b);
    ls.role = 2u;
    return ls;
  } else {
    if (!env_lights || !(params.environment.power > 0.0)) return ls;
    EnvSample es = env_sample(params.environment, u[4]);
    ls.valid = es.pdf > 0.0 && dot(ng, es.dir) > 0.0;
    ls.wi = es.dir;
    ls.pdf = es.pdf;
    ls.radiance = env_texels[es.texel].rgb * params.env_scale.rgb;
    ls.role = 4u;
  }
  ls.ray_dir = ls.wi;
  return ls;
}

// One bounce of a shaded path: what the hit (or miss) of its ray at
// `depth` adds, its light samples, and its next ray.
// `attr`: the hit's attribute id (the primitive id in one level).
void shade_path(inout PathState st, uvec2 pixel, uint k, Ray ray, Hit h, uint attr, GpuTriangle tri, vec3 ng,
                float dist, float cone, Surface s) {
  const uint depth = push.depth;
  const uint seed = sample_seed(pixel, k);
  const bool path = params.integrator == INTEGRATOR_PATH;
  const uint bounces = path ? params.max_bounces : 1u;
  // The direct integrator shades the default light's sky as an ambient
  // term, not as an environment to sample.
  const bool ambient_sky = !path && HAS_DEFAULT_LIGHT;
  const bool env_lights = HAS_ENVIRONMENT && !ambient_sky;
  const uint dims = RENDER_DIMS_PER_BOUNCE + (ambient_sky ? params.ao_samples : 0u);
  vec3 radiance = st.radiance.rgb, beta = st.beta.rgb;
  const float bsdf_pdf_in = st.beta.w;  // the pdf of the BSDF sample that made `ray`; 0 for the camera ray
  vec3 dir = ray.dir_tmax.xyz;
  if (depth > 0u) g_bounce++;
  else g_primary++;
  if (h.prim == HIT_NONE) {
    if (depth == 0u && params.env_visible == 0u) {
      radiance += params.background.rgb;
    } else if (env_lights) {
      float w = depth == 0u ? 1.0 : power_heuristic(bsdf_pdf_in, env_pdf(params.environment, dir));
      radiance += beta * w * env_radiance(dir);
    }
    st.radiance.rgb = radiance;
    return;
  }
  GpuMaterial m = materials[material_ids[attr]];
  vec3 winding = cross(tri.v1.xyz - tri.v0.xyz, tri.v2.xyz - tri.v0.xyz);
  if (HAS_EMISSION && s.emission != vec3(0.0) && emits_towards(m, winding, -dir)) {
    float w = 1.0;
    if (depth > 0u && HAS_AREA_LIGHTS) {
      float area = 0.5 * length(winding);
      float cos_light = dot(winding, -dir) / (2.0 * area * length(dir));
      float light_pdf = pdf_area_to_solid_angle(emitter_probability(attr, area) / area, dist * dist, cos_light);
      w = power_heuristic(bsdf_pdf_in, light_pdf);
    }
    radiance += beta * w * s.emission;
  }
  if (depth == bounces) {  // the last segment only gathers what it sees
    st.radiance.rgb = radiance;
    return;
  }

  vec3 p = offset_ray(hit_point(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, h.u, h.v), ng);
  vec3 wo_world = -normalize(dir);
  ShadingFrame frame = make_frame(s.ns);
  vec3 wo = to_local(frame, wo_world);
  BsdfInput bsdf = BsdfInput(s.base.rgb, s.metallic, s.roughness);
  uint d0 = 1u + depth * dims;

  // The sample points of this bounce (RENDER_DIMS_PER_BOUNCE pairs) that
  // it uses, in one rolled loop: one copy of the samplers' code, not five.
  // The BSDF's pair only when the next ray is traced (on the last bounce it
  // only looks for emitters and the environment), the emitter's with
  // emissive triangles, the environment's with an environment to sample:
  // the direct integrator under the default light draws none.
  const bool traces_next = !(depth + 1u == bounces && !HAS_EMISSION && !env_lights);
  const uint used = (traces_next ? 0x3u : 0u) | (HAS_AREA_LIGHTS && params.emitters.count != 0u ? 0xCu : 0u) |
                    (env_lights && params.environment.power > 0.0 ? 0x10u : 0u);
  vec2 u[RENDER_DIMS_PER_BOUNCE];
  [[dont_unroll]] for (uint j = 0u; j < RENDER_DIMS_PER_BOUNCE; ++j)
    u[j] = (used & (1u << j)) != 0u ? sample_point(params.sampler_kind, params.seed, pixel, k, params.spp, d0 + j)
                                    : vec2(0.0);

  // Next-event estimation: every punctual light (the file's), the default
  // light, one emissive triangle and one environment direction, each a
  // light sample evaluated by one BSDF evaluation in one loop (one copy of
  // bsdf_eval), MIS-weighted against the BSDF where the light has a pdf.
  const uint punctual = HAS_PUNCTUAL ? params.light_count : 0u;
  [[dont_unroll]] for (uint i = 0u; i < punctual + 3u; ++i) {
    LightSample ls = light_sample(i, punctual, p, ng, u, env_lights);
    if (!ls.valid) continue;
    vec3 f = bsdf_eval(bsdf, wo, to_local(frame, ls.wi));
    if (f == vec3(0.0)) continue;
    vec3 light = beta * f * ls.radiance;
    if (ls.pdf > 0.0) light *= power_heuristic(ls.pdf, bsdf_pdf(bsdf, wo, to_local(frame, ls.wi))) / ls.pdf;
    add_light(radiance, p, ls.ray_dir, ls.distance, light, ray_seed(seed, depth, ls.role));
  }
  // The direct integrator's ambient term of the default light's sky on the
  // base colour, with AO rays when asked for (the path integrator has the
  // sky as a constant environment instead): ao = (open rays) / n, each AO
  // ray that escapes adds 1 / n of the term.
  if (ambient_sky) {
    vec3 ambient = beta * s.base.rgb * params.light_dir.w * s.occlusion;
    if (params.ao_samples == 0u) {
      radiance += ambient;
    } else {
      vec3 share = ambient / float(params.ao_samples);
      [[dont_unroll]] for (uint j = 0u; j < params.ao_samples; ++j) {
        vec3 d = cosine_direction(ng, sample_point(params.sampler_kind, params.seed, pixel, k, params.spp, d0 + 5u + j));
        g_ao++;
        add_shadow_ray(p, d, params.ao_distance, share, ray_seed(seed, depth, 8u + j));
      }
    }
  }
  st.radiance.rgb = radiance;
  // The BSDF sample: the next ray. On the last bounce it only looks for
  // emitters and the environment: without either it is not traced.
  if (!traces_next) return;
  const vec2 u_misc = u[1];
  BsdfSample bs = bsdf_sample(bsdf, wo, u[0], u_misc.x);
  if (!(bs.pdf > 0.0) || bs.weight == vec3(0.0)) return;
  vec3 wi_world = to_world(frame, bs.wi);
  if (dot(ng, wi_world) <= 0.0) return;  // into the surface by its geometry: the path ends
  beta *= bs.weight;
  if (path && depth + 1u >= params.rr_depth) {
    float q = min(max(beta.r, max(beta.g, beta.b)), 0.95);
    if (!(u_misc.y < q)) return;
    beta /= q;
  }
  st.beta = vec4(beta, bs.pdf);
  st.cone = cone;
  g_continues = true;
  g_next_ray = Ray(vec4(p, 0.0), vec4(wi_world, 1.0 / 0.0));
  g_next_seed = ray_seed(seed, depth + 1u, 0u);
}

// Appends the continuing paths' next rays to queue 1 - q: one atomic per
// subgroup. Uniform control flow.
void append_next_rays() {
  uvec4 ballot = subgroupBallot(g_continues);
  uint total = subgroupBallotBitCount(ballot);
  uint offset = subgroupBallotExclusiveBitCount(ballot);
  uint base = 0u;
  if (subgroupElect() && total > 0u) base = atomicAdd(queues.ray_count[1u - push.queue], total);
  base = subgroupBroadcastFirst(base);
  if (g_continues) {
    uint slot = queue_base(1u - push.queue) + base + offset;
    rays[slot] = g_next_ray;
    if (push.seeds != 0u) ray_seeds[slot] = g_next_seed;
    ray_paths[slot] = g_path;
  }
}

void record_stats() {
  uint p = subgroupAdd(g_primary), b = subgroupAdd(g_bounce), s = subgroupAdd(g_shadow), a = subgroupAdd(g_ao);
  uint m = subgroupMax(g_max_count);
  if (subgroupElect()) {
    if (p != 0u) ADD64(stats.primary_lo, stats.primary_hi, p);
    if (b != 0u) ADD64(stats.bounce_lo, stats.bounce_hi, b);
    if (s != 0u) ADD64(stats.shadow_lo, stats.shadow_hi, s);
    if (a != 0u) ADD64(stats.ao_lo, stats.ao_hi, a);
    if (m != 0u) atomicMax(stats.max_count, m);
  }
}

void main() {
  uint i = linear_invocation_id();
  if (i < queues.ray_count[push.queue]) {
    uint slot = queue_base(push.queue) + i;
    g_path = push.depth == 0u ? i : ray_paths[slot];
    const bool camera = push.mode == WF_GENERATE_CAMERA;
    // The path's pixel and sample follow from its index (wavefront.h).
    const uvec2 pixel = pixel_of(push.tile_first + (camera ? g_path / push.sample_count : g_path));
    const uint k = push.sample_begin + g_path % push.sample_count;
    // Its state: implicit at bounce 0 but for the filter weight.
    PathState st;
    if (push.depth == 0u) {
      st.radiance = vec4(0.0, 0.0, 0.0, camera ? paths[g_path].radiance.w : 0.0);
      st.beta = vec4(1.0, 1.0, 1.0, 0.0);
      st.cone = 0.0;
    } else {
      st = paths[g_path];
    }
    Ray ray = rays[slot];
    Hit h = hits[i];
    TraceHitInfo info = hit_info[i];
    const uint mode = params.view_mode;
    // The surface, evaluated at one place for every kind of path that needs it.
    Surface s;
    GpuTriangle tri;
    uint attr = h.prim;
    vec3 ng = vec3(0.0);
    float dist = 0.0, cone = st.cone;
    bool needs_surface = h.prim != HIT_NONE &&
                         (!camera || mode == VIEW_SHADED || mode == VIEW_NORMALS || mode == VIEW_BASE_COLOUR);
    if (needs_surface) {
      vec3 dir = ray.dir_tmax.xyz;
      tri = triangles[info.slot];
      bool mirrored = false;
      if (HAS_INSTANCES) {  // the mesh's triangle to the world, wound as the flattened one (instance.h)
        g_instance = instance_shading[info.instance];
        attr = floatBitsToUint(tri.v0.w);
        mirrored = g_instance.normal_to_world[0].w != 0.0;
        vec3 a = instance_point(tri.v0.xyz), b = instance_point(tri.v1.xyz), c = instance_point(tri.v2.xyz);
        tri.v0.xyz = a;
        tri.v1.xyz = mirrored ? c : b;
        tri.v2.xyz = mirrored ? b : c;
      }
      ng = facing_geometric_normal(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, dir);
      dist = h.t * length(dir);
      cone += dist * params.cone_spread;
      s = surface_at(attr, corner_slots(attr, mirrored), tri, h.u, h.v, ng, dir, cone);
    }
    if (!camera) {
      AovPixel a;
      a.normal = vec4(needs_surface ? s.ns : vec3(0.0), uintBitsToFloat(info.nodes_visited));
      a.depth = h.t;
      a.prim = h.prim;
      a.u = h.u;
      a.v = h.v;
      a.albedo = vec4(needs_surface ? s.base.rgb : vec3(0.0), 1.0);
      aov_records[g_path] = a;
    } else {
      if (mode != VIEW_SHADED) {
        g_primary++;
        st.radiance.rgb = inspection_value(h, info, s);
      } else {
        shade_path(st, pixel, k, ray, h, attr, tri, ng, dist, cone, s);
      }
      // What the later stages read: the radiance (and the weight) always,
      // the throughput and cone of a path that goes on.
      paths[g_path].radiance = st.radiance;
      paths[g_path].shadow_count = g_shadow_rays;
      if (g_continues) {
        paths[g_path].beta = st.beta;
        paths[g_path].cone = st.cone;
      }
    }
  }
  append_next_rays();
  record_stats();
}
