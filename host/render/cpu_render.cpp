#include "render/cpu_render.hpp"

namespace vkrt {

Ray camera_ray(const gpu::RenderPush& p, uint32_t x, uint32_t y) {
  float sx = (2.0f * (float(x) + 0.5f) / float(p.width)) - 1.0f;
  float sy = 1.0f - (2.0f * (float(y) + 0.5f) / float(p.height));
  glm::vec3 dir = glm::vec3(p.forward) + sx * glm::vec3(p.right) + sy * glm::vec3(p.up);
  return Ray{glm::vec4(glm::vec3(p.origin), 0.0f), glm::vec4(dir, INFINITY)};
}

glm::vec3 shade_hit(const Scene& scene, const gpu::RenderPush& p, uint32_t prim, const glm::vec3& dir) {
  const glm::vec3* v = &scene.positions[3 * size_t(prim)];
  glm::vec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
  float len = glm::length(n);
  n = len > 0.0f ? n / len : -dir / glm::length(dir);
  if (glm::dot(n, dir) > 0.0f) n = -n;
  glm::vec3 base = glm::vec3(scene.materials[scene.material_ids[prim]].base_color);
  float ambient = p.light_dir.w;
  return base * (ambient + (1.0f - ambient) * std::max(glm::dot(n, glm::vec3(p.light_dir)), 0.0f));
}

std::vector<Ray> camera_rays(const gpu::RenderPush& p) {
  std::vector<Ray> rays;
  rays.reserve(size_t(p.width) * p.height);
  for (uint32_t y = 0; y < p.height; ++y)
    for (uint32_t x = 0; x < p.width; ++x) rays.push_back(camera_ray(p, x, y));
  return rays;
}

CpuRender render_reference(const Scene& scene, const gpu::RenderPush& p) {
  std::vector<Ray> rays = camera_rays(p);
  CpuRender out;
  out.hits = trace_reference_bvh(scene.positions, rays);
  out.image.width = p.width;
  out.image.height = p.height;
  out.image.pixels.resize(rays.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    glm::vec3 c = out.hits[i].prim == gpu::HIT_NONE
                      ? glm::vec3(p.background)
                      : shade_hit(scene, p, out.hits[i].prim, glm::vec3(rays[i].dir_tmax));
    out.image.pixels[i] = glm::vec4(c, 1.0f);
  }
  return out;
}

}  // namespace vkrt
