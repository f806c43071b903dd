// The viewer's window (GLFW): creation with a clear error when there is no
// display, the Vulkan surface, and the input of a frame (mouse, keys,
// dropped files) collected by callbacks. GLFW is used from the main thread only.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace vkrt::view {

// No display to open a window on (no DISPLAY / WAYLAND_DISPLAY, or the
// server refused): the CLI says so in one line and exits non-zero.
struct NoDisplayError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What happened since the last take_input().
struct FrameInput {
  glm::dvec2 cursor{0.0};        // position, window pixels
  glm::dvec2 cursor_delta{0.0};  // motion since the last frame
  double wheel = 0.0;            // vertical scroll steps
  bool left = false, middle = false, right = false;  // buttons held
  bool shift = false;
  std::vector<int> keys_pressed;           // GLFW_KEY_* pressed this frame
  std::vector<std::string> dropped_files;  // paths dropped onto the window
};

class Window {
 public:
  // Throws NoDisplayError when GLFW cannot reach a display or Vulkan.
  Window(uint32_t width, uint32_t height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  std::vector<std::string> vulkan_instance_extensions() const;
  VkSurfaceKHR create_surface(VkInstance instance) const;  // throws on failure

  // The framebuffer size; 0 x 0 while minimised (also when simulated).
  VkExtent2D framebuffer_extent() const;
  bool minimised() const;
  bool should_close() const;

  void poll_events();
  void wait_events(double timeout_s);  // while minimised: no busy loop
  FrameInput take_input();
  bool key_down(int key) const;

  void set_size(uint32_t width, uint32_t height);
  void set_title(const std::string& title);
  void iconify();
  void restore();
  // Acts as a platform that reports a 0 x 0 framebuffer while minimised
  // (X11 without a window manager iconifies nothing; see view_script.hpp).
  void simulate_minimised(bool on) { simulated_minimised_ = on; }

 private:
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_scroll(GLFWwindow* w, double dx, double dy);
  static void on_drop(GLFWwindow* w, int count, const char** paths);
  GLFWwindow* window_ = nullptr;
  FrameInput input_;
  glm::dvec2 last_cursor_{0.0};
  bool have_cursor_ = false;
  bool simulated_minimised_ = false;
};

}  // namespace vkrt::view
