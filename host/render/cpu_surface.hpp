// The CPU mirror of shaders/lib/surface.glsl: the surface at a hit from the
// host's shading data (render/shading_data.hpp), with the same shared
// functions in the same order, so that the CPU reference renderer shades
// from the same numbers as the render pass.
#pragma once
#include <cstdint>

#include "material.h"
#include "render/shading_data.hpp"
#include "scene/scene.hpp"

namespace vkrt {

class CpuSurfaces {
 public:
  CpuSurfaces(const Scene& scene, const ShadingData& data) : scene_(scene), data_(data) {}

  // surface_at: primitive `prim` at barycentrics (u, v), ray direction
  // `dir`, cone width `cone_width`; ng the facing geometric normal.
  gpu::Surface at(uint32_t prim, float u, float v, glm::vec3 ng, glm::vec3 dir, float cone_width) const;
  // alpha_test.glsl traversal_accepts: the alpha test of a hit.
  bool accepts(uint32_t prim, float u, float v, uint32_t seed) const;
  // wf_shade.comp emission_at: the emission at barycentrics b, level 0.
  glm::vec3 emission_at(uint32_t prim, glm::vec2 b) const;

 private:
  glm::vec4 sample_texture(const gpu::GpuTextureRef& ref, glm::vec2 uv0, glm::vec2 uv1, glm::vec2 lod_base) const;
  glm::vec4 bilinear(const gpu::GpuTexture& tex, const gpu::TextureTaps& taps) const;
  bool has(uint32_t feature) const { return (data_.features & feature) != 0; }
  const Scene& scene_;
  const ShadingData& data_;
};

// wavefront.glsl sample_seed.
uint32_t sample_seed(glm::uvec2 pixel, uint32_t k);

}  // namespace vkrt
