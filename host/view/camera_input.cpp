#include "view/camera_input.hpp"

#include <algorithm>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace vkrt::view {

void apply_camera_input(CameraRig& rig, const FrameInput& in, const Window& window, VkExtent2D extent, double seconds,
                        bool mouse, bool keys) {
  const glm::dvec2 d = in.cursor_delta;
  const double height = std::max<double>(extent.height, 1.0);
  if (mouse) {
    bool pan = in.middle || (in.left && in.shift);
    if (pan && d != glm::dvec2(0.0)) rig.pan(float(-d.x / height), float(d.y / height));
    else if (in.left && d != glm::dvec2(0.0))
      rig.orbit(float(-d.x * ORBIT_RADIANS_PER_PIXEL), float(-d.y * ORBIT_RADIANS_PER_PIXEL));
    if (in.right && d != glm::dvec2(0.0))
      rig.look(float(-d.x * LOOK_RADIANS_PER_PIXEL), float(-d.y * LOOK_RADIANS_PER_PIXEL));
    if (in.wheel != 0.0) rig.zoom(float(in.wheel));
  }
  if (!keys) return;
  glm::vec3 move(0.0f);
  if (window.key_down(GLFW_KEY_W)) move.z += 1.0f;
  if (window.key_down(GLFW_KEY_S)) move.z -= 1.0f;
  if (window.key_down(GLFW_KEY_D)) move.x += 1.0f;
  if (window.key_down(GLFW_KEY_A)) move.x -= 1.0f;
  if (window.key_down(GLFW_KEY_E)) move.y += 1.0f;
  if (window.key_down(GLFW_KEY_Q)) move.y -= 1.0f;
  if (move != glm::vec3(0.0f)) rig.fly(move, float(std::min(seconds, 0.1)), in.shift);
}

}  // namespace vkrt::view
