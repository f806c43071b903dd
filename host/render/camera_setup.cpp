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

gpu::RenderPush make_render_push(const Camera& camera, uint32_t width, uint32_t height, const LightSetup& light,
                                 uint32_t node_count) {
  gpu::RenderPush push{};
  float tan_half = std::tan(0.5f * camera.yfov);
  float aspect = float(width) / float(height);
  glm::vec3 right = glm::normalize(glm::cross(camera.forward, camera.up));
  push.origin = glm::vec4(camera.position, 0.0f);
  push.forward = glm::vec4(camera.forward, 0.0f);
  push.right = glm::vec4(right * tan_half * aspect, 0.0f);
  push.up = glm::vec4(camera.up * tan_half, 0.0f);
  glm::vec3 towards = light.towards_light;
  if (glm::length(towards) == 0.0f)  // default: from behind the camera, upper left
    towards = -camera.forward + 0.6f * camera.up - 0.4f * right;
  push.light_dir = glm::vec4(glm::normalize(towards), light.ambient);
  push.background = glm::vec4(light.background, 1.0f);
  push.width = width;
  push.height = height;
  push.node_count = node_count;
  return push;
}

}  // namespace vkrt
