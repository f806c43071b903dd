#include "render/cpu_render.hpp"

#include "camera.h"
#include "gpu/render_pass.hpp"
#include "render/cpu_surface.hpp"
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

// Shades one camera sample as render_main.glsl's shaded_colour does.
class SampleShader {
 public:
  SampleShader(const Scene& scene, const gpu::RenderParams& p, const ReferenceBvh& bvh, const CpuSurfaces& surfaces,
               const CpuRenderOptions& o)
      : scene_(scene), p_(p), bvh_(bvh), surfaces_(surfaces), options_(o) {}

  bool ambiguous = false;  // set when a traced ray passes near an edge (find_ambiguous)
  float lit_sum = 0;

  // The closest hit that passes the alpha test of a ray with `seed`.
  RefHit trace(const Ray& ray, uint32_t seed) {
    if (options_.find_ambiguous && !ambiguous) ambiguous = near_edge(ray);
    return bvh_.trace(ray, [&](uint32_t prim, double u, double v) {
      return surfaces_.accepts(prim, float(u), float(v), seed);
    });
  }

  glm::vec3 colour(const Ray& ray, glm::uvec2 pixel, uint32_t k) {
    uint32_t seed = sample_seed(pixel, k);
    RefHit h = trace(ray, seed);
    if (h.prim == gpu::HIT_NONE) return glm::vec3(p_.background);
    const glm::vec3* v = &scene_.positions[3 * size_t(h.prim)];
    float u = float(h.u), w = float(h.v);
    glm::vec3 dir(ray.dir_tmax);
    glm::vec3 ng = gpu::facing_geometric_normal(v[0], v[1], v[2], dir);
    gpu::Surface s = surfaces_.at(h.prim, u, w, ng, dir, float(h.t) * glm::length(dir) * p_.cone_spread);
    glm::vec3 origin = gpu::offset_ray(gpu::hit_point(v[0], v[1], v[2], u, w), ng);
    glm::vec3 l(p_.light_dir);
    float n_dot_l = glm::dot(s.ns, l);
    float lit = 0.0f;
    if (glm::dot(ng, l) > 0.0f && n_dot_l > 0.0f) {
      lit = 1.0f;
      if (p_.shadows && trace(Ray{glm::vec4(origin, 0.0f), glm::vec4(l, INFINITY)}, seed ^ 0x5bd1e995u).prim != gpu::HIT_NONE)
        lit = 0.0f;
    }
    lit_sum += lit;
    float ao = 1.0f;
    if (p_.ao_samples > 0) {
      uint32_t open = 0;
      for (uint32_t j = 0; j < p_.ao_samples; ++j) {
        glm::vec3 d = gpu::cosine_direction(ng, gpu::sample_point(p_.sampler_kind, p_.seed, pixel, k, p_.spp, 1 + j));
        if (trace(Ray{glm::vec4(origin, 0.0f), glm::vec4(d, p_.ao_distance)}, seed ^ (0x27d4eb2du * (j + 1u))).prim ==
            gpu::HIT_NONE)
          open++;
      }
      ao = float(open) / float(p_.ao_samples);
    }
    return gpu::shade_colour(glm::vec3(s.base), p_.light_dir.w, ao * s.occlusion, n_dot_l, lit) + s.emission;
  }

 private:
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
  const CpuSurfaces& surfaces_;
  const CpuRenderOptions& options_;
};

}  // namespace

CpuRender render_reference(const Scene& scene, const gpu::RenderParams& p, const CpuRenderOptions& options) {
  ReferenceBvh bvh(scene.positions);
  ShadingData data = make_shading_data(scene);
  CpuSurfaces surfaces(scene, data);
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
    SampleShader shader(scene, p, bvh, surfaces, options);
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
