// Camera choice (from the scene, or framed automatically) and its pinhole
// parameters for the render pass.
#pragma once
#include <cstdint>

#include "render_push.h"
#include "scene/scene.hpp"

namespace vkrt {

// A camera that sees the whole box: looking at its centre from the +z side,
// slightly above, at a distance that fits the bounding sphere in the view.
Camera frame_camera(const Bounds& bounds, float yfov = 0.7854f);

// The scene's camera if it has one, else frame_camera(scene bounds).
Camera scene_camera(const Scene& scene);

struct LightSetup {
  glm::vec3 towards_light{0.0f};  // zero: a default relative to the camera
  float ambient = 0.2f;
  glm::vec3 background{0.05f, 0.05f, 0.08f};
};

gpu::RenderPush make_render_push(const Camera& camera, uint32_t width, uint32_t height, const LightSetup& light,
                                 uint32_t node_count);

}  // namespace vkrt
