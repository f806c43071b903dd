// What shading reads, made once from the scene on the host: the GPU
// materials, mip-mapped texture records and texels, the per-corner vertex
// attributes the scene has, the lights (render/lighting_data.hpp), and the
// features the shading kernel must compile in. The GPU gets copies (render/gpu_shading.hpp upload_shading); the
// CPU mirror renderer reads these very vectors, so both shade from the same
// numbers (the same mip levels, the same packed texels).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "material.h"
#include "render/lighting_data.hpp"
#include "render/render_settings.hpp"
#include "render_push.h"
#include "scene/scene.hpp"

namespace vkrt {

struct ShadingData {
  uint32_t features = 0;  // RENDER_FEATURE_* the scene needs
  std::vector<gpu::GpuMaterial> materials;
  std::vector<gpu::GpuTexture> textures;
  std::vector<uint32_t> texels;  // packed RGBA8, every texture's levels
  // 3 per triangle (its corners), empty unless the feature is on:
  std::vector<glm::vec4> normals;    // RENDER_FEATURE_NORMALS: xyz (zero: use the geometric normal)
  std::vector<glm::vec4> tangents;   // RENDER_FEATURE_NORMAL_MAPS: xyz, w = +-1
  std::vector<glm::vec4> texcoords;  // RENDER_FEATURE_TEXTURES: (uv0, uv1)
  std::vector<glm::vec4> colors;     // RENDER_FEATURE_COLORS: linear RGBA
  LightingData lighting;             // its features are in `features` too
};

// Throws vkrt::Error naming the scene when its textures need more than
// 2^32 texels. `settings`: the integrator and the lighting options.
// `two_levels`: the attributes are the meshes' (Scene::instances'
// MeshAttributes, by attribute id, in their own space) and the features
// have RENDER_FEATURE_INSTANCES: the shading of a two-level structure.
ShadingData make_shading_data(const Scene& scene, const RenderSettings& settings = {}, bool two_levels = false);

// The mip levels of an RGBA8 image (level 0 first, down to 1 x 1): each
// texel of level l + 1 is the mean of the (up to) 2 x 2 texels of level l
// above it; sRGB images are averaged in linear space and encoded again
// (exactly rounded, image.hpp linear_to_srgb8), alpha linearly.
std::vector<std::vector<uint8_t>> make_mip_levels(const std::vector<uint8_t>& rgba8, uint32_t width, uint32_t height,
                                                  bool srgb);

uint32_t pack_rgba8(const uint8_t* p);

}  // namespace vkrt
