// Materials as the render pass reads them (std430), shared by the shaders
// and the CPU mirror renderer: glTF 2.0 metallic-roughness (§3.9) with
// normal, occlusion and emissive textures, alpha modes, double-sided, two
// texture coordinate sets and KHR_texture_transform, mip-mapped textures
// with ray-cone level of detail. The texel fetches stay outside this header
// (they read buffers); everything computed from fetched values is here.
#ifndef VKRT_MATERIAL_H
#define VKRT_MATERIAL_H
#include "glsl_cpp.h"
#include "light_sampling.h"
#include "sampling.h"
#include "shading.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, ALPHA_OPAQUE, 0u);
VKRT_CONST(uint, ALPHA_MASK, 1u);
VKRT_CONST(uint, ALPHA_BLEND, 2u);

// A material's use of a texture: uv' = mat2(transform) * uv + offset
// (KHR_texture_transform: T * R * S; identity without the extension),
// reading texture coordinate set `texcoord`.
struct GpuTextureRef {
  vec4 transform;  // (m00, m10, m01, m11): the columns of the 2x2 part
  vec2 offset;
  int texture;     // index into the texture records, -1: none
  uint texcoord;   // 0 or 1
};

struct GpuMaterial {
  vec4 base_color;  // linear RGBA factor
  vec4 emissive;    // rgb: linear factor x KHR_materials_emissive_strength; w: alpha cutoff
  vec4 factors;     // metallic, roughness, normal scale, occlusion strength
  uint alpha_mode;  // ALPHA_*
  uint double_sided;
  uint pad0;
  uint pad1;
  GpuTextureRef base_color_texture;          // sRGB
  GpuTextureRef metallic_roughness_texture;  // linear: G roughness, B metallic
  GpuTextureRef normal_texture;              // linear tangent-space normal, scaled by factors.z
  GpuTextureRef occlusion_texture;           // linear R, mixed in by factors.w
  GpuTextureRef emissive_texture;            // sRGB
};

VKRT_FN vec2 transform_uv(GpuTextureRef r, vec2 uv0, vec2 uv1) {
  vec2 uv = r.texcoord == 1u ? uv1 : uv0;
  return vec2(r.transform.x * uv.x + r.transform.z * uv.y, r.transform.y * uv.x + r.transform.w * uv.y) + r.offset;
}

// Ray cones (Akenine-Moller et al., "Texture Level of Detail Strategies for
// Real-Time Ray Tracing", Ray Tracing Gems, ch. 20, 2019): a ray carries a
// cone of width w at its hit; the texture level there is
//   lambda = 0.5 log2(texel_area / world_area) + log2(w / |n . d|)
// with texel_area the triangle's area in texels (uv area x width x height of
// level 0) and world_area its area in the scene. The camera's cone spreads
// by one pixel's angle per unit distance. This part is the texture-
// independent term: 0.5 log2(uv_area / world_area) + log2(w / |n . d|);
// add 0.5 log2(width x height) per texture.
VKRT_FN float cone_lod_base(float uv_area, float world_area, float cone_width, float cos_incidence) {
  if (!(uv_area > 0.0f) || !(world_area > 0.0f) || !(cone_width > 0.0f)) return 0.0f;
  return 0.5f * log2(uv_area / world_area) + log2(cone_width / max(abs(cos_incidence), 1e-4f));
}

VKRT_FN float texture_lod_of(uint width, uint height, uint levels, float lod_base) {
  float lod = lod_base + 0.5f * log2(float(width) * float(height));
  return clamp(lod, 0.0f, float(levels - 1u));
}

// --- The surface at a hit ------------------------------------------------------
// What shading reads at a hit: the material's factors times its textures
// (fetched by the caller: (1, 1, 1, 1) for a slot without a texture) and the
// vertex colour (1 without COLOR_0), glTF §3.9.2: base colour = factor x
// texture x COLOR_0; metallic = factor x B, roughness = factor x G of the
// metallic-roughness texture; occlusion = 1 + strength x (R - 1); emission
// = factor x texture (rgb).
struct Surface {
  vec4 base;          // linear RGBA
  float metallic;
  float roughness;
  float occlusion;    // of the ambient (sky) term, 1 = none
  vec3 emission;      // linear radiance, what the surface emits towards the viewer
  vec3 ns;            // unit shading normal on the side the ray came from
};

VKRT_FN Surface make_surface(GpuMaterial m, vec4 base_tex, vec4 mr_tex, vec4 occ_tex, vec4 emissive_tex,
                             vec4 vertex_colour, vec3 ns) {
  Surface s;
  s.base = m.base_color * base_tex * vertex_colour;
  s.metallic = clamp(m.factors.x * mr_tex.z, 0.0f, 1.0f);
  s.roughness = clamp(m.factors.y * mr_tex.y, 0.0f, 1.0f);
  s.occlusion = 1.0f + m.factors.w * (occ_tex.x - 1.0f);
  s.emission = vec3(m.emissive.x * emissive_tex.x, m.emissive.y * emissive_tex.y, m.emissive.z * emissive_tex.z);
  s.ns = ns;
  return s;
}

// The area of a triangle's texture coordinates (for cone_lod_base; its
// world-space area is light_sampling.h's triangle_area).
VKRT_FN float uv_area(vec2 a, vec2 b, vec2 c) {
  vec2 e1 = b - a, e2 = c - a;
  return 0.5f * abs(e1.x * e2.y - e1.y * e2.x);
}

// A uniform number in [0, 1) for the stochastic alpha of `prim` met by the
// ray with `seed` (hash of the pixel, the sample and the ray's role).
VKRT_FN float alpha_random(uint seed, uint prim) {
  return float(hash_u32(seed ^ hash_u32(prim + 0x68E31DA4u)) >> 8u) * (1.0f / 16777216.0f);
}

// --- Alpha ---------------------------------------------------------------------
// MASK: opaque where alpha >= cutoff, else not there (glTF §3.9.4). BLEND:
// stochastic transparency, the surface is there with probability alpha,
// decided by `u` in [0, 1), a hash of the ray and the primitive, so that a
// ray and the CPU mirror make the same choice.
VKRT_FN bool alpha_passes(uint mode, float alpha, float cutoff, float u) {
  if (mode == ALPHA_MASK) return alpha >= cutoff;
  if (mode == ALPHA_BLEND) return u < alpha;
  return true;
}

// --- Normal mapping ------------------------------------------------------------
// The shading normal from a tangent-space normal-map texel (linear, [0,1]
// encoded), scaled in x and y by `scale` (glTF normalTexture.scale), in the
// frame (tangent, bitangent = sign * cross(n, tangent), n); n is the
// interpolated (unit, facing) normal. Falls back to n for degenerate input.
VKRT_FN vec3 normal_mapped(vec3 n, vec4 tangent, vec3 texel, float scale) {
  vec3 t = vec3(tangent.x, tangent.y, tangent.z);
  t = t - dot(t, n) * n;
  float len = length(t);
  if (!(len > 1e-6f)) return n;
  t = t / len;
  vec3 b = (tangent.w < 0.0f ? -1.0f : 1.0f) * cross(n, t);
  vec3 m = texel * 2.0f - 1.0f;
  m = vec3(m.x * scale, m.y * scale, m.z);
  vec3 r = m.x * t + m.y * b + m.z * n;
  float rl = length(r);
  return rl > 1e-6f ? r / rl : n;
}

VKRT_NAMESPACE_END
#endif
