#include "render/cpu_render.hpp"

#include "camera.h"
#include "gpu/render_pass.hpp"
#include "filter.h"
#include "sampling.h"
#include "shading.h"
#include "util/parallel_for.hpp"

namespace vkrt {

Ray camera_ray(const gpu::RenderParams& p, glm::vec2 pos) {
  glm::vec3 dir = gpu::camera_direction(glm::vec3(p.forward), glm::vec3(p.right), glm::vec3(p.up), p.width, p.height, pos);
  return Ray{glm::vec4(glm::vec3(p.origin), 0.0f), glm::vec4(dir, INFINITY)};
}

Ray camera_ray(const gpu::RenderParams& p, uint32_t x, uint32_t y) {
  return camera_ray(p, glm::vec2(float(x), float(y)) + 0.5f);
}

std::vector<Ray> camera_rays(const gpu::RenderParams& p) {
  std::vector<Ray> rays;
  rays.reserve(size_t(p.width) * p.height);
  for (uint32_t y = 0; y < p.height; ++y)
    for (uint32_t x = 0; x < p.width; ++x) rays.push_back(camera_ray(p, x, y));
  return rays;
}

namespace {

// Shades one camera sample as render_main.glsl's sample_colour does.
class SampleShader {
 public:
  SampleShader(const Scene& scene, const gpu::RenderParams& p, const ReferenceBvh& bvh, const CpuRenderOptions& o)
      : scene_(scene), p_(p), bvh_(bvh), options_(o) {}

  bool ambiguous = false;  // set when a traced ray passes near an edge (find_ambiguous)
  float lit_sum = 0;

  RefHit trace(const Ray& ray) {
    if (options_.find_ambiguous && !ambiguous) ambiguous = near_edge(ray);
    return bvh_.trace(ray);
  }

  glm::vec3 colour(const Ray& ray, glm::uvec2 pixel, uint32_t k) {
    RefHit h = trace(ray);
    if (h.prim == gpu::HIT_NONE) return glm::vec3(p_.background);
    const glm::vec3* v = &scene_.positions[3 * size_t(h.prim)];
    float u = float(h.u), w = float(h.v);
    glm::vec3 ng = gpu::facing_geometric_normal(v[0], v[1], v[2], glm::vec3(ray.dir_tmax));
    glm::vec3 ns = ng;
    if (!scene_.normals.empty()) {
      const glm::vec3* n = &scene_.normals[3 * size_t(h.prim)];
      ns = gpu::facing_shading_normal(n[0], n[1], n[2], u, w, ng);
    }
    glm::vec3 base = base_colour(h.prim, u, w);
    glm::vec3 origin = gpu::offset_ray(gpu::hit_point(v[0], v[1], v[2], u, w), ng);
    glm::vec3 l(p_.light_dir);
    float n_dot_l = glm::dot(ns, l);
    float lit = 0.0f;
    if (glm::dot(ng, l) > 0.0f && n_dot_l > 0.0f) {
      lit = 1.0f;
      if (p_.shadows && trace(Ray{glm::vec4(origin, 0.0f), glm::vec4(l, INFINITY)}).prim != gpu::HIT_NONE) lit = 0.0f;
    }
    lit_sum += lit;
    float ao = 1.0f;
    if (p_.ao_samples > 0) {
      uint32_t open = 0;
      for (uint32_t j = 0; j < p_.ao_samples; ++j) {
        glm::vec3 d = gpu::cosine_direction(ng, gpu::sample_point(p_.sampler_kind, p_.seed, pixel, k, p_.spp, 1 + j));
        if (trace(Ray{glm::vec4(origin, 0.0f), glm::vec4(d, p_.ao_distance)}).prim == gpu::HIT_NONE) open++;
      }
      ao = float(open) / float(p_.ao_samples);
    }
    return gpu::shade_colour(base, p_.light_dir.w, ao, n_dot_l, lit);
  }

 private:
  glm::vec3 base_colour(uint32_t prim, float u, float v) const {
    const Material& m = scene_.materials[scene_.material_ids[prim]];
    glm::vec3 base(m.base_color);
    if (!m.base_color_texture.used() || scene_.texcoords.empty()) return base;
    const Texture& t = scene_.textures[size_t(m.base_color_texture.texture)];
    const glm::vec2* c = &scene_.texcoords[3 * size_t(prim)];
    glm::vec2 uv = gpu::interpolate_uv(c[0], c[1], c[2], u, v);
    gpu::TextureTaps taps = gpu::texture_taps(texture_record(t, 0), uv);
    auto texel = [&](uint32_t i) { return gpu::unpack_srgb8(packed_texel(t, i)); };
    glm::vec4 tex = gpu::blend_taps(texel(taps.texels.x), texel(taps.texels.y), texel(taps.texels.z),
                                    texel(taps.texels.w), taps.frac);
    return base * glm::vec3(tex);
  }

  // Some triangle's plane is crossed within [tmin, tmax] within
  // edge_epsilon of the triangle's boundary.
  bool near_edge(const Ray& ray) const {
    RefRay r = prepare_ref_ray(ray);
    if (!r.valid) return false;
    for (size_t i = 0; i < scene_.positions.size(); i += 3) {
      RefSolution s = solve_ref_triangle(r, &scene_.positions[i]);
      if (s.degenerate || s.t < r.tmin || s.t > r.tmax) continue;
      if (std::abs(s.min_bary()) < options_.edge_epsilon) return true;
    }
    return false;
  }

  const Scene& scene_;
  const gpu::RenderParams& p_;
  const ReferenceBvh& bvh_;
  const CpuRenderOptions& options_;
};

}  // namespace

CpuRender render_reference(const Scene& scene, const gpu::RenderParams& p, const CpuRenderOptions& options) {
  ReferenceBvh bvh(scene.positions);
  size_t pixels = size_t(p.width) * p.height;
  CpuRender out;
  out.image.width = p.width;
  out.image.height = p.height;
  out.image.pixels.resize(pixels);
  out.centre_hits.resize(pixels);
  out.ambiguous.assign(pixels, 0);
  out.lit.assign(pixels, 0.0f);
  parallel_for_interleaved(pixels, options.threads, [&](size_t i) {
    glm::uvec2 pixel(uint32_t(i % p.width), uint32_t(i / p.width));
    SampleShader shader(scene, p, bvh, options);
    glm::vec4 sums(0.0f);
    for (uint32_t k = 0; k < p.spp; ++k) {
      glm::vec2 offset =
          gpu::filter_offset(p.filter_kind, gpu::sample_point(p.sampler_kind, p.seed, pixel, k, p.spp, 0));
      float w = gpu::filter_weight(p.filter_kind, offset);
      glm::vec3 c = shader.colour(camera_ray(p, glm::vec2(pixel) + 0.5f + offset), pixel, k);
      sums += glm::vec4(w * c, w);
    }
    out.image.pixels[i] = glm::vec4(glm::vec3(sums) / sums.w, 1.0f);
    out.centre_hits[i] = bvh.trace(camera_ray(p, pixel.x, pixel.y));
    out.ambiguous[i] = shader.ambiguous;
    out.lit[i] = shader.lit_sum / float(p.spp);
  });
  return out;
}

}  // namespace vkrt
