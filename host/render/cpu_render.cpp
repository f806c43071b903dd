#include "render/cpu_render.hpp"

#include "camera.h"
#include "gpu/render_pass.hpp"
#include "render/cpu_surface.hpp"
#include "bsdf.h"
#include "lights.h"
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

// Shades one camera sample as the wavefront stages do (wf_shade.comp, then
// wf_resolve.comp for the shadow rays), step for step, with the same shared
// functions and the same order of sums; visibility from the
// double-precision reference.
class SampleShader {
 public:
  SampleShader(const Scene& scene, const ShadingData& data, const gpu::RenderParams& p, const ReferenceBvh& bvh,
               const CpuSurfaces& surfaces, const CpuRenderOptions& o)
      : scene_(scene), data_(data), p_(p), bvh_(bvh), surfaces_(surfaces), options_(o) {}

  bool ambiguous = false;  // set when a traced ray passes near an edge (find_ambiguous)
  float lit_sum = 0;       // the default light's visibility at the camera rays' hits

  // The closest hit that passes the alpha test of a ray with `seed`.
  RefHit trace(const Ray& ray, uint32_t seed) {
    if (options_.find_ambiguous && !ambiguous) ambiguous = near_edge(ray);
    return bvh_.trace(ray, [&](uint32_t prim, double u, double v) {
      return surfaces_.accepts(prim, float(u), float(v), seed);
    });
  }

  glm::vec3 colour(const Ray& camera, glm::uvec2 pixel, uint32_t k) {
    using namespace gpu;
    const uint32_t seed = sample_seed(pixel, k);
    const bool path = p_.integrator == INTEGRATOR_PATH;
    const uint32_t bounces = path ? p_.max_bounces : 1u;
    const bool ambient_sky = !path && has(RENDER_FEATURE_DEFAULT_LIGHT);
    const bool env_lights = has(RENDER_FEATURE_ENVIRONMENT) && !ambient_sky;
    const uint32_t dims = RENDER_DIMS_PER_BOUNCE + (ambient_sky ? p_.ao_samples : 0u);
    const EnvironmentMap& env = data_.lighting.environment;
    auto env_radiance = [&](glm::vec3 d) { return env.radiance(d) * glm::vec3(p_.env_scale); };
    auto point = [&](uint32_t dim) { return sample_point(p_.sampler_kind, p_.seed, pixel, k, p_.spp, dim); };
    auto visibility = [&](glm::vec3 o, glm::vec3 wi, float distance, uint32_t s) {
      if (p_.shadows == 0u) return 1.0f;
      return trace(Ray{glm::vec4(o, 0.0f), glm::vec4(wi, distance)}, s).prim == HIT_NONE ? 1.0f : 0.0f;
    };
    Ray ray = camera;
    glm::vec3 radiance(0.0f), beta(1.0f);
    float bsdf_pdf_in = 0.0f, cone = 0.0f;
    for (uint32_t depth = 0;; ++depth) {
      glm::vec3 dir(ray.dir_tmax);
      RefHit h = trace(ray, ray_seed(seed, depth, 0u));
      if (h.prim == HIT_NONE) {
        if (depth == 0u && p_.env_visible == 0u) {
          radiance += glm::vec3(p_.background);
        } else if (env_lights) {
          float w = depth == 0u ? 1.0f : power_heuristic(bsdf_pdf_in, env.pdf(dir));
          radiance += beta * w * env_radiance(dir);
        }
        break;
      }
      const glm::vec3* v = &scene_.positions[3 * size_t(h.prim)];
      float u = float(h.u), vv = float(h.v);
      glm::vec3 ng = facing_geometric_normal(v[0], v[1], v[2], dir);
      float dist = float(h.t) * glm::length(dir);
      cone += dist * p_.cone_spread;
      Surface s = surfaces_.at(h.prim, u, vv, ng, dir, cone);
      const GpuMaterial& m = data_.materials[scene_.material_ids[h.prim]];
      glm::vec3 winding = glm::cross(v[1] - v[0], v[2] - v[0]);
      if (has(RENDER_FEATURE_EMISSION) && s.emission != glm::vec3(0.0f) && emits_towards(m, winding, -dir)) {
        float w = 1.0f;
        if (depth > 0u && has(RENDER_FEATURE_AREA_LIGHTS)) {
          float area = 0.5f * glm::length(winding);
          float cos_light = glm::dot(winding, -dir) / (2.0f * area * glm::length(dir));
          float light_pdf = pdf_area_to_solid_angle(emitter_probability(h.prim, area) / area, dist * dist, cos_light);
          w = power_heuristic(bsdf_pdf_in, light_pdf);
        }
        radiance += beta * w * s.emission;
      }
      if (depth == bounces) break;

      glm::vec3 p = offset_ray(hit_point(v[0], v[1], v[2], u, vv), ng);
      glm::vec3 wo_world = -glm::normalize(dir);
      ShadingFrame frame = make_frame(s.ns);
      glm::vec3 wo = to_local(frame, wo_world);
      BsdfInput bsdf{glm::vec3(s.base), s.metallic, s.roughness};
      uint32_t d0 = 1u + depth * dims;

      // Light samples, as wf_shade.comp makes them: the punctual lights, the
      // default light, an emissive triangle, the environment, then the
      // ambient term's AO rays; each shadowed one a shadow ray whose light
      // wf_resolve adds after the shading, in the order made (with shadows
      // off, added at once, but the AO rays).
      std::vector<std::pair<glm::vec3, bool>> shadowed;  // light, unoccluded
      auto add_light = [&](glm::vec3 o, glm::vec3 wi, float distance, glm::vec3 light, uint32_t s) {
        if (p_.shadows == 0u) {
          radiance += light;
          return true;
        }
        bool open = visibility(o, wi, distance, s) > 0.0f;
        shadowed.push_back({light, open});
        return open;
      };
      if (has(RENDER_FEATURE_PUNCTUAL)) {
        for (uint32_t i = 0; i < p_.light_count; ++i) {
          LightIncidence li = light_incidence(data_.lighting.lights[i], p);
          if (glm::dot(ng, li.wi) <= 0.0f) continue;
          glm::vec3 f = bsdf_eval(bsdf, wo, to_local(frame, li.wi));
          if (f == glm::vec3(0.0f) || li.irradiance == glm::vec3(0.0f)) continue;
          add_light(p, li.wi, li.distance, beta * f * li.irradiance, ray_seed(seed, depth, 16u + i));
        }
      }
      if (has(RENDER_FEATURE_DEFAULT_LIGHT)) {
        glm::vec3 l(p_.light_dir);
        if (glm::dot(ng, l) > 0.0f) {
          glm::vec3 f = bsdf_eval(bsdf, wo, to_local(frame, l));
          if (f != glm::vec3(0.0f)) {
            bool open = add_light(p, l, INFINITY, beta * f * (BSDF_PI * (1.0f - p_.light_dir.w)), ray_seed(seed, depth, 1u));
            if (depth == 0) lit_sum += open ? 1.0f : 0.0f;
          }
        }
      }
      if (has(RENDER_FEATURE_AREA_LIGHTS) && p_.emitters.count > 0u) {
        LightSlot slot = light_slot(p_.emitters.count, point(d0 + 2u));
        LightPick pick = light_pick(data_.lighting.distribution.table[slot.slot], slot);
        const GpuTriangle& et = data_.lighting.emitters[pick.index];
        uint32_t prim = glm::floatBitsToUint(et.v0.w);
        glm::vec3 v0(et.v0), v1(et.v1), v2(et.v2);
        glm::vec2 b = triangle_sample_barycentrics(point(d0 + 3u));
        glm::vec3 lw = glm::cross(v1 - v0, v2 - v0);
        float area = 0.5f * glm::length(lw);
        glm::vec3 q = triangle_point(v0, v1, v2, b);
        glm::vec3 to_light = q - p;
        float d2 = glm::dot(to_light, to_light);
        glm::vec3 wi = to_light / std::sqrt(d2);
        const GpuMaterial& lm = data_.materials[scene_.material_ids[prim]];
        float cos_light = glm::dot(lw, -wi) / (2.0f * area);
        float light_pdf = pdf_area_to_solid_angle(pick.probability / area, d2, cos_light);
        if (light_pdf > 0.0f && glm::dot(ng, wi) > 0.0f && emits_towards(lm, lw, -wi)) {
          glm::vec3 f = bsdf_eval(bsdf, wo, to_local(frame, wi));
          if (f != glm::vec3(0.0f)) {
            glm::vec3 q_off = offset_ray(q, glm::dot(lw, wi) < 0.0f ? glm::normalize(lw) : -glm::normalize(lw));
            glm::vec3 to_q = q_off - p;
            float w = power_heuristic(light_pdf, bsdf_pdf(bsdf, wo, to_local(frame, wi)));
            add_light(p, glm::normalize(to_q), glm::length(to_q),
                      beta * f * surfaces_.emission_at(prim, b) * (w / light_pdf), ray_seed(seed, depth, 2u));
          }
        }
      }
      if (env_lights && p_.environment.power > 0.0f) {
        gpu::EnvSample es = env_sample(env.tables(), p_.environment, point(d0 + 4u));
        if (es.pdf > 0.0f && glm::dot(ng, es.dir) > 0.0f) {
          glm::vec3 f = bsdf_eval(bsdf, wo, to_local(frame, es.dir));
          if (f != glm::vec3(0.0f)) {
            float w = power_heuristic(es.pdf, bsdf_pdf(bsdf, wo, to_local(frame, es.dir)));
            add_light(p, es.dir, INFINITY,
                      beta * f * (glm::vec3(env.texels[es.texel]) * glm::vec3(p_.env_scale)) * (w / es.pdf),
                      ray_seed(seed, depth, 4u));
          }
        }
      }
      if (ambient_sky) {
        // ao = (open rays) / n: each AO ray that escapes adds 1 / n of the term.
        glm::vec3 ambient = beta * glm::vec3(s.base) * p_.light_dir.w * s.occlusion;
        if (p_.ao_samples == 0u) {
          radiance += ambient;
        } else {
          glm::vec3 share = ambient / float(p_.ao_samples);
          for (uint32_t j = 0; j < p_.ao_samples; ++j) {
            glm::vec3 d = cosine_direction(ng, point(d0 + 5u + j));
            bool open =
                trace(Ray{glm::vec4(p, 0.0f), glm::vec4(d, p_.ao_distance)}, ray_seed(seed, depth, 8u + j)).prim == HIT_NONE;
            shadowed.push_back({share, open});
          }
        }
      }
      for (const auto& [light, open] : shadowed)
        if (open) radiance += light;
      if (depth + 1u == bounces && !has(RENDER_FEATURE_EMISSION) && !env_lights) break;
      glm::vec2 u_dir = point(d0), u_misc = point(d0 + 1u);
      BsdfSample bs = bsdf_sample(bsdf, wo, u_dir, u_misc.x);
      if (!(bs.pdf > 0.0f) || bs.weight == glm::vec3(0.0f)) break;
      glm::vec3 wi_world = to_world(frame, bs.wi);
      if (glm::dot(ng, wi_world) <= 0.0f) break;
      beta *= bs.weight;
      bsdf_pdf_in = bs.pdf;
      if (path && depth + 1u >= p_.rr_depth) {
        float q = std::min(std::max(beta.x, std::max(beta.y, beta.z)), 0.95f);
        if (!(u_misc.y < q)) break;
        beta /= q;
      }
      ray = Ray{glm::vec4(p, 0.0f), glm::vec4(wi_world, INFINITY)};
    }
    return radiance;
  }

 private:
  bool has(uint32_t feature) const { return (data_.features & feature) != 0; }
  float emitter_probability(uint32_t prim, float area) const {
    float power = area * gpu::luminance(glm::vec3(data_.materials[scene_.material_ids[prim]].emissive));
    return p_.emitters.total_power > 0.0f ? power / p_.emitters.total_power : 0.0f;
  }
  static bool emits_towards(const gpu::GpuMaterial& m, glm::vec3 winding, glm::vec3 to_viewer) {
    return m.double_sided != 0u || glm::dot(winding, to_viewer) > 0.0f;
  }
  static uint32_t ray_seed(uint32_t seed, uint32_t depth, uint32_t role) {
    return gpu::hash_u32(seed ^ (depth * 0x27d4eb2du + role * 0x165667b1u));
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
  const ShadingData& data_;
  const gpu::RenderParams& p_;
  const ReferenceBvh& bvh_;
  const CpuSurfaces& surfaces_;
  const CpuRenderOptions& options_;
};

}  // namespace

CpuRender render_reference(const Scene& scene, const gpu::RenderParams& p, const CpuRenderOptions& options) {
  return render_reference(scene, make_shading_data(scene), p, options);
}

CpuRender render_reference(const Scene& scene, const ShadingData& data, const gpu::RenderParams& p,
                           const CpuRenderOptions& options) {
  ReferenceBvh bvh(scene.positions);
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
    SampleShader shader(scene, data, p, bvh, surfaces, options);
    glm::vec4 sums(0.0f);
    for (uint32_t k = 0; k < p.spp; ++k) {
      glm::vec2 offset =
          gpu::filter_offset(p.filter_kind, gpu::sample_point(p.sampler_kind, p.seed, pixel, k, p.spp, 0));
      float w = gpu::filter_weight(p.filter_kind, offset);
      Ray ray = camera_ray(p, glm::vec2(pixel) + 0.5f + offset);
      if (p.right.w > 0.0f) {  // the thin lens, as wf_generate.comp's camera_ray_lens
        const glm::vec2 u = gpu::sample_point(p.sampler_kind, p.seed, pixel, k, p.spp, gpu::RENDER_DIM_LENS);
        const glm::vec3 lens = gpu::lens_offset(glm::vec3(p.right), p.right.w, glm::vec3(p.up), p.up.w, u);
        ray.origin_tmin = glm::vec4(glm::vec3(p.origin) + lens, 0.0f);
        ray.dir_tmax = glm::vec4(gpu::lens_direction(glm::vec3(ray.dir_tmax), lens, p.focus_distance), INFINITY);
      }
      glm::vec3 c = shader.colour(ray, pixel, k);
      sums += glm::vec4(w * c, w);
    }
    out.image.pixels[i] = glm::vec4(glm::vec3(sums) / sums.w, 1.0f);
    // The AOVs' pixel-centre ray, with the alpha test of its own seed (wf_generate.comp WF_GENERATE_AOV).
    const uint32_t centre_seed = sample_seed(pixel, 0xFFFFFFFFu);
    out.centre_hits[i] = bvh.trace(camera_ray(p, pixel.x, pixel.y), [&](uint32_t prim, double u, double v) {
      return surfaces.accepts(prim, float(u), float(v), centre_seed);
    });
    out.ambiguous[i] = shader.ambiguous;
    out.lit[i] = shader.lit_sum / float(p.spp);
  });
  return out;
}

}  // namespace vkrt
