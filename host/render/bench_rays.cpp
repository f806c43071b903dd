#include "render/bench_rays.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "render/camera_setup.hpp"
#include "render/cpu_render.hpp"
#include "sampling.h"

namespace vkrt {
namespace {

// Per-ray random numbers from the render pass's 32-bit hash (sampling.h).
double unit_random(uint32_t seed, uint32_t index, uint32_t k) {
  return double(gpu::hash_u32(gpu::hash_u32(seed * 0x9e3779b9u + index) + k)) / 4294967296.0;
}

// Cosine-weighted direction about unit n (Malley's method).
glm::dvec3 cosine_direction(const glm::dvec3& n, double u1, double u2) {
  const double r = std::sqrt(u1), phi = 2.0 * M_PI * u2;
  const glm::dvec3 a = std::fabs(n.x) > 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  const glm::dvec3 t = glm::normalize(glm::cross(a, n)), b = glm::cross(n, t);
  return r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0, 1.0 - u1)) * n;
}

}  // namespace

BenchRays make_bench_rays(const Scene& scene, uint32_t width, uint32_t height, uint32_t seed, const Camera* camera) {
  BenchRays out;
  const Bounds bounds = scene.bounds();
  const Camera view = camera ? *camera : frame_camera(bounds, DEFAULT_YFOV, float(width) / float(height));
  const gpu::RenderParams push = make_render_params(view, width, height, LightSetup{}, 0);
  out.primary = camera_rays(push);
  const ReferenceBvh reference(scene.positions);
  out.primary_ref = reference.trace_all(out.primary);

  // Offset of a secondary origin: relative to the scene size, far above the
  // float rounding of the hit point, far below any feature of the scenes.
  const double offset = 1e-5 * std::max(1e-30, double(glm::length(bounds.extent())));
  const glm::dvec3 light = glm::normalize(glm::dvec3(glm::vec3(push.light_dir)));
  const float ao_length = 0.2f * glm::length(bounds.extent());
  for (size_t i = 0; i < out.primary.size(); ++i) {
    const RefHit& h = out.primary_ref[i];
    if (h.prim == gpu::HIT_NONE) continue;
    const Ray& r = out.primary[i];
    const glm::dvec3 o(glm::vec3(r.origin_tmin)), d(glm::vec3(r.dir_tmax));
    const glm::vec3* v = &scene.positions[3 * size_t(h.prim)];
    glm::dvec3 n = glm::cross(glm::dvec3(v[1]) - glm::dvec3(v[0]), glm::dvec3(v[2]) - glm::dvec3(v[0]));
    n = glm::normalize(n);
    if (glm::dot(n, d) > 0) n = -n;
    const glm::dvec3 p = o + h.t * d + offset * n;
    out.shadow.push_back({glm::vec4(glm::vec3(p), 0.0f), glm::vec4(glm::vec3(light), INFINITY)});
    const glm::dvec3 bounce = cosine_direction(n, unit_random(seed, uint32_t(i), 0), unit_random(seed, uint32_t(i), 1));
    out.diffuse.push_back({glm::vec4(glm::vec3(p), 0.0f), glm::vec4(glm::vec3(bounce), INFINITY)});
    const glm::dvec3 occlusion = cosine_direction(n, unit_random(seed, uint32_t(i), 2), unit_random(seed, uint32_t(i), 3));
    out.ao.push_back({glm::vec4(glm::vec3(p), 0.0f), glm::vec4(glm::vec3(occlusion), ao_length)});
  }
  out.shadow_ref = reference.trace_all(out.shadow);
  out.diffuse_ref = reference.trace_all(out.diffuse);
  out.ao_ref = reference.trace_all(out.ao);

  Camera closeup = view;
  closeup.yfov = 2.0f * std::atan(CLOSEUP_FOV_FRACTION * std::tan(0.5f * closeup.yfov));
  out.closeup = camera_rays(make_render_params(closeup, width, height, LightSetup{}, 0));
  out.closeup_ref = reference.trace_all(out.closeup);
  out.random = random_rays(bounds, uint32_t(out.primary.size() / 4), seed);
  out.random_ref = reference.trace_all(out.random);
  return out;
}

std::vector<Ray> random_rays(const Bounds& bounds, uint32_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.1f, 1.1f);
  glm::vec3 e = bounds.extent();
  auto point = [&] {  // z, y, x: one order for every compiler (GCC's, with which the figures were measured)
    const float z = u(rng), y = u(rng), x = u(rng);
    return bounds.lo + glm::vec3(x, y, z) * e;
  };
  std::vector<Ray> rays;
  rays.reserve(count);
  for (uint32_t i = 0; i < count; ++i) {
    glm::vec3 a = point(), b = point();
    rays.push_back({glm::vec4(a, 0.0f), glm::vec4(b - a, INFINITY)});
  }
  return rays;
}

std::vector<Ray> edge_rays(const Scene& scene, uint32_t width, uint32_t height, uint32_t count, uint32_t seed) {
  std::vector<Ray> rays;
  if (scene.triangle_count() == 0) return rays;
  const glm::vec3 eye = frame_camera(scene.bounds(), DEFAULT_YFOV, float(width) / float(height)).position;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<uint32_t> triangle(0, scene.triangle_count() - 1), which(0, 5);
  rays.reserve(count);
  for (uint32_t i = 0; i < count; ++i) {
    const glm::vec3* v = &scene.positions[3 * size_t(triangle(rng))];
    uint32_t k = which(rng);
    // 0-2: a corner; 3-5: the midpoint of edge (k - 3, k - 2 mod 3).
    glm::vec3 target = k < 3 ? v[k] : 0.5f * (v[k - 3] + v[(k - 2) % 3]);
    rays.push_back({glm::vec4(eye, 0.0f), glm::vec4(target - eye, INFINITY)});
  }
  return rays;
}

std::vector<Ray> nonfinite_rays(uint32_t count) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const glm::vec4 origins[] = {glm::vec4(nan, 0, 0, 0), glm::vec4(0, inf, 0, 0), glm::vec4(0, 0, -inf, 0),
                               glm::vec4(0, 0, 0, 0), glm::vec4(0, 0, 0, 0), glm::vec4(0, 0, 0, nan)};
  const glm::vec4 dirs[] = {glm::vec4(0, 0, 1, inf), glm::vec4(1, 0, 0, inf), glm::vec4(0, 1, 0, inf),
                            glm::vec4(nan, 1, 0, inf), glm::vec4(inf, -inf, 0, inf), glm::vec4(1, 1, 1, inf)};
  std::vector<Ray> rays;
  rays.reserve(count);
  for (uint32_t i = 0; i < count; ++i) rays.push_back({origins[i % 6], dirs[i % 6]});
  return rays;
}

}  // namespace vkrt
