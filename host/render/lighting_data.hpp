// What lights a scene, made once on the host for the GPU and the CPU mirror:
// the file's punctual lights, its emissive triangles with a light-power
// distribution over them, and the environment (an --env map, an --sky
// colour, or for a file without any light the default light's constant sky
// of ambient radiance). A file without lights keeps today's default light:
// the directional light from the camera's upper left and its ambient term
// (render_push.h default_light), and the load summary says so.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "lights.h"
#include "render/environment.hpp"
#include "render/light_distribution.hpp"
#include "render/render_settings.hpp"
#include "render_push.h"
#include "scene/scene.hpp"
#include "triangle.h"

namespace vkrt {

// The part of RenderParams the lighting decides (make_render_params copies it).
struct LightingInfo {
  uint32_t features = 0;      // RENDER_FEATURE_PUNCTUAL | AREA_LIGHTS | ENVIRONMENT
  uint32_t light_count = 0;
  bool default_light = true;
  bool env_visible = false;   // camera rays that miss see the environment (an --env map), not the background
  glm::vec3 env_scale{1.0f};
  gpu::GpuLightDistribution emitters{};
  gpu::GpuEnvironment environment{};
  // One line for the load summary: what lights the scene, e.g. "lit by 1
  // punctual light and 2 emissive triangles" or "no light in the file: the
  // default light (a directional light and a constant sky)".
  std::string summary;
};

struct LightingData {
  LightingInfo info;
  std::vector<gpu::GpuLight> lights;
  // In the distribution's order, world space; primitive id in v0.w (two
  // levels: its attribute id, and v1.w = 1 where its instance mirrors the
  // mesh, whose corners 1 and 2 it swaps; else 0). The same triangles in
  // the same order either way.
  std::vector<gpu::GpuTriangle> emitters;
  LightDistribution distribution;
  EnvironmentMap environment;              // a 1 x 1 black map when nothing lights from afar
};

// `settings`: its lighting options and the default light's ambient level.
// `two_levels`: the emitters from the scene's instances (Scene::instances,
// rendered in two levels) instead of its flattened triangles.
LightingData make_lighting_data(const Scene& scene, const RenderSettings& settings, bool two_levels = false);

}  // namespace vkrt
