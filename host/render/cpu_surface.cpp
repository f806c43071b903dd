#include "render/cpu_surface.hpp"

#include "shading.h"

namespace vkrt {

namespace {
glm::vec4 corner_mix(glm::vec4 a, glm::vec4 b, glm::vec4 c, float u, float v) {
  return (1.0f - u - v) * a + u * b + v * c;
}
}  // namespace

uint32_t sample_seed(glm::uvec2 pixel, uint32_t k) {
  return gpu::hash_u32(gpu::hash_u32(pixel.x + 0x9E3779B9u * pixel.y) ^ k * 0x85EBCA77u);
}

glm::vec4 CpuSurfaces::bilinear(const gpu::GpuTexture& tex, const gpu::TextureTaps& taps) const {
  auto texel = [&](uint32_t i) { return gpu::unpack_texel(tex.flags, data_.texels[i]); };
  return gpu::blend_taps(texel(taps.texels.x), texel(taps.texels.y), texel(taps.texels.z), texel(taps.texels.w),
                         taps.frac);
}

glm::vec4 CpuSurfaces::sample_texture(const gpu::GpuTextureRef& ref, glm::vec2 uv0, glm::vec2 uv1,
                                      glm::vec2 lod_base) const {
  if (!has(gpu::RENDER_FEATURE_TEXTURES) || ref.texture < 0) return glm::vec4(1.0f);
  const gpu::GpuTexture& tex = data_.textures[size_t(ref.texture)];
  glm::vec2 uv = gpu::transform_uv(ref, uv0, uv1);
  float lod = gpu::texture_lod_of(tex.width, tex.height, tex.levels, ref.texcoord == 1u ? lod_base.y : lod_base.x);
  gpu::TrilinearTaps t = gpu::trilinear_taps(tex, uv, lod);
  glm::vec4 a = bilinear(tex, t.a);
  return t.t > 0.0f ? glm::mix(a, bilinear(tex, t.b), t.t) : a;
}

gpu::Surface CpuSurfaces::at(uint32_t prim, float u, float v, glm::vec3 ng, glm::vec3 dir, float cone_width) const {
  const gpu::GpuMaterial& m = data_.materials[scene_.material_ids[prim]];
  const size_t c = 3 * size_t(prim);
  glm::vec3 ns = ng;
  if (has(gpu::RENDER_FEATURE_NORMALS))
    ns = gpu::facing_shading_normal(glm::vec3(data_.normals[c]), glm::vec3(data_.normals[c + 1]),
                                    glm::vec3(data_.normals[c + 2]), u, v, ng);
  glm::vec4 base_tex(1.0f), mr_tex(1.0f), occ_tex(1.0f), emissive_tex(1.0f), colour(1.0f);
  if (has(gpu::RENDER_FEATURE_TEXTURES)) {
    const glm::vec4 *t = &data_.texcoords[c];
    glm::vec4 uvs = corner_mix(t[0], t[1], t[2], u, v);
    const glm::vec3* p = &scene_.positions[c];
    float world_area = gpu::triangle_area(p[0], p[1], p[2]);
    float cos_incidence = glm::dot(ng, dir) / glm::length(dir);
    glm::vec2 lod(gpu::cone_lod_base(gpu::uv_area(glm::vec2(t[0]), glm::vec2(t[1]), glm::vec2(t[2])), world_area,
                                     cone_width, cos_incidence),
                  gpu::cone_lod_base(gpu::uv_area(glm::vec2(t[0].z, t[0].w), glm::vec2(t[1].z, t[1].w),
                                                  glm::vec2(t[2].z, t[2].w)),
                                     world_area, cone_width, cos_incidence));
    glm::vec2 uv0(uvs.x, uvs.y), uv1(uvs.z, uvs.w);
    base_tex = sample_texture(m.base_color_texture, uv0, uv1, lod);
    mr_tex = sample_texture(m.metallic_roughness_texture, uv0, uv1, lod);
    occ_tex = sample_texture(m.occlusion_texture, uv0, uv1, lod);
    if (has(gpu::RENDER_FEATURE_EMISSION)) emissive_tex = sample_texture(m.emissive_texture, uv0, uv1, lod);
    if (has(gpu::RENDER_FEATURE_NORMAL_MAPS) && m.normal_texture.texture >= 0) {
      glm::vec4 tangent = corner_mix(data_.tangents[c], data_.tangents[c + 1], data_.tangents[c + 2], u, v);
      ns = gpu::normal_mapped(ns, tangent, glm::vec3(sample_texture(m.normal_texture, uv0, uv1, lod)), m.factors.z);
    }
  }
  if (has(gpu::RENDER_FEATURE_COLORS)) colour = corner_mix(data_.colors[c], data_.colors[c + 1], data_.colors[c + 2], u, v);
  gpu::Surface s = gpu::make_surface(m, base_tex, mr_tex, occ_tex, emissive_tex, colour, ns);
  if (!has(gpu::RENDER_FEATURE_EMISSION)) s.emission = glm::vec3(0.0f);
  return s;
}

glm::vec3 CpuSurfaces::emission_at(uint32_t prim, glm::vec2 b) const {
  const gpu::GpuMaterial& m = data_.materials[scene_.material_ids[prim]];
  glm::vec3 e(m.emissive);
  if (has(gpu::RENDER_FEATURE_TEXTURES) && m.emissive_texture.texture >= 0) {
    const size_t c = 3 * size_t(prim);
    glm::vec4 uvs = corner_mix(data_.texcoords[c], data_.texcoords[c + 1], data_.texcoords[c + 2], b.x, b.y);
    e *= glm::vec3(sample_texture(m.emissive_texture, glm::vec2(uvs.x, uvs.y), glm::vec2(uvs.z, uvs.w), glm::vec2(-1e30f)));
  }
  return e;
}

bool CpuSurfaces::accepts(uint32_t prim, float u, float v, uint32_t seed) const {
  const gpu::GpuMaterial& m = data_.materials[scene_.material_ids[prim]];
  if (m.alpha_mode == gpu::ALPHA_OPAQUE) return true;
  float alpha = m.base_color.w;
  const size_t c = 3 * size_t(prim);
  if (has(gpu::RENDER_FEATURE_TEXTURES) && m.base_color_texture.texture >= 0) {
    glm::vec4 uvs = corner_mix(data_.texcoords[c], data_.texcoords[c + 1], data_.texcoords[c + 2], u, v);
    alpha *= sample_texture(m.base_color_texture, glm::vec2(uvs.x, uvs.y), glm::vec2(uvs.z, uvs.w), glm::vec2(-1e30f)).w;
  }
  if (has(gpu::RENDER_FEATURE_COLORS))
    alpha *= corner_mix(data_.colors[c], data_.colors[c + 1], data_.colors[c + 2], u, v).w;
  return gpu::alpha_passes(m.alpha_mode, alpha, m.emissive.w, gpu::alpha_random(seed, prim));
}

}  // namespace vkrt
