#include "render/camera_setup.hpp"

#include <cmath>

namespace vkrt {

Camera frame_camera(const Bounds& bounds, float yfov) {
  Camera camera;
  camera.yfov = yfov;
  if (bounds.empty()) {
    camera.position = glm::vec3(0, 0, 1);
    return camera;
  }
  glm::vec3 centre = bounds.centre();
  float radius = 0.5f * glm::length(bounds.extent());
  if (!(radius > 0.0f)) radius = 1.0f;
  glm::vec3 view = glm::normalize(glm::vec3(0.0f, 0.25f, 1.0f));  // from the front, slightly above
  float distance = radius / std::sin(0.5f * yfov) * 1.05f;
  camera.position = centre + view * distance;
  camera.forward = -view;
  camera.up = glm::normalize(glm::vec3(0, 1, 0) - glm::dot(glm::vec3(0, 1, 0), camera.forward) * camera.forward);
  return camera;
}

Camera scene_camera(const Scene& scene) { return scene.camera ? *scene.camera : frame_camera(scene.bounds()); }

gpu::RenderParams make_render_params(const Camera& camera, uint32_t width, uint32_t height, const LightSetup& light,
                                     uint32_t node_count) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.light = light;
  return make_render_params(camera, settings, Bounds{}, node_count, LightingInfo{});
}

gpu::RenderParams make_render_params(const Camera& camera, const RenderSettings& s, const Bounds& scene_bounds,
                                     uint32_t node_count, const LightingInfo& lighting) {
  gpu::RenderParams p{};
  float tan_half = std::tan(0.5f * camera.yfov);
  float aspect = float(s.width) / float(s.height);
  glm::vec3 right = glm::normalize(glm::cross(camera.forward, camera.up));
  p.origin = glm::vec4(camera.position, 0.0f);
  p.forward = glm::vec4(camera.forward, 0.0f);
  p.right = glm::vec4(right * tan_half * aspect, 0.0f);
  p.up = glm::vec4(camera.up * tan_half, 0.0f);
  glm::vec3 towards = s.light.towards_light;
  if (glm::length(towards) == 0.0f)  // default: from behind the camera, upper left
    towards = -camera.forward + 0.6f * camera.up - 0.4f * right;
  p.light_dir = glm::vec4(glm::normalize(towards), s.light.ambient);
  p.background = glm::vec4(s.light.background, 1.0f);
  p.width = s.width;
  p.height = s.height;
  p.node_count = node_count;
  p.seed = s.seed;
  p.spp = s.spp;
  p.sampler_kind = s.sampler;
  p.filter_kind = s.filter;
  p.ao_samples = s.ao_samples;
  float diagonal = scene_bounds.empty() ? 1.0f : glm::length(scene_bounds.extent());
  p.ao_distance = s.ao_distance > 0.0f ? s.ao_distance : 0.2f * (diagonal > 0.0f ? diagonal : 1.0f);
  p.shadows = s.shadows ? 1u : 0u;
  p.write_aov = s.aovs ? 1u : 0u;
  p.view_mode = s.view_mode;
  // One pixel's angle: the spread of the camera's ray cones (texture LOD).
  p.cone_spread = 2.0f * tan_half / float(s.height);
  p.integrator = s.integrator;
  p.max_bounces = s.integrator == gpu::INTEGRATOR_PATH ? s.max_bounces : 1;
  p.rr_depth = s.rr_depth;
  p.light_count = lighting.light_count;
  p.default_light = lighting.default_light ? 1u : 0u;
  p.env_visible = lighting.env_visible ? 1u : 0u;
  p.env_scale = glm::vec4(lighting.env_scale, 0.0f);
  p.emitters = lighting.emitters;
  p.environment = lighting.environment;
  return p;
}

}  // namespace vkrt
