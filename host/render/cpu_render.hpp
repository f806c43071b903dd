// CPU reference of the render pass: the same camera rays and shading as
// shaders/render.comp, with visibility from the double-precision brute-force
// reference. Used by the image tests.
#pragma once
#include <vector>

#include "gpu/render_pass.hpp"
#include "ref/brute_force.hpp"

namespace vkrt {

// The primary ray through pixel (x, y), as render.comp computes it.
Ray camera_ray(const gpu::RenderPush& push, uint32_t x, uint32_t y);

// Every pixel's primary ray, row by row from the top.
std::vector<Ray> camera_rays(const gpu::RenderPush& push);

// Lambert shading of a hit on triangle `prim` (render.comp / shade.glsl).
glm::vec3 shade_hit(const Scene& scene, const gpu::RenderPush& push, uint32_t prim, const glm::vec3& dir);

struct CpuRender {
  Image image;
  std::vector<RefHit> hits;
};
CpuRender render_reference(const Scene& scene, const gpu::RenderPush& push);

}  // namespace vkrt
