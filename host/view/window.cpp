#include "view/window.hpp"

#include <algorithm>
#include <cstdlib>

#define GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "check.hpp"
#include "vk/vk_check.hpp"

namespace vkrt::view {

namespace {

std::string g_last_glfw_error;

void on_glfw_error(int code, const char* description) {
  g_last_glfw_error = std::string(description ? description : "unknown") + " (GLFW error " + std::to_string(code) + ")";
}

// GLFW is initialised once per process and terminated at exit.
void init_glfw() {
  static bool initialised = false;
  if (initialised) return;
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit())
    throw NoDisplayError("no display to open a window on: " + g_last_glfw_error +
                         "; run under X or Wayland, or headless with xvfb-run -a vkrt view ...");
  std::atexit(glfwTerminate);
  initialised = true;
  if (!glfwVulkanSupported()) throw NoDisplayError("GLFW finds no Vulkan loader or surface support: " + g_last_glfw_error);
}

}  // namespace

Window::Window(uint32_t width, uint32_t height, const std::string& title) {
  init_glfw();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!window_) throw NoDisplayError("cannot create a window: " + g_last_glfw_error);
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, on_key);
  glfwSetScrollCallback(window_, on_scroll);
  glfwSetDropCallback(window_, on_drop);
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
}

std::vector<std::string> Window::vulkan_instance_extensions() const {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw NoDisplayError("GLFW knows no Vulkan surface extensions for this display: " + g_last_glfw_error);
  return std::vector<std::string>(names, names + count);
}

VkSurfaceKHR Window::create_surface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkResult result = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
  if (result != VK_SUCCESS)
    throw Error(std::string("cannot create the window's Vulkan surface: ") + vk_result_name(result) + " " +
                g_last_glfw_error);
  return surface;
}

VkExtent2D Window::framebuffer_extent() const {
  if (minimised()) return {0, 0};
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

bool Window::minimised() const { return simulated_minimised_ || glfwGetWindowAttrib(window_, GLFW_ICONIFIED); }
bool Window::should_close() const { return glfwWindowShouldClose(window_); }
void Window::poll_events() { glfwPollEvents(); }
void Window::wait_events(double timeout_s) { glfwWaitEventsTimeout(timeout_s); }
bool Window::key_down(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }
void Window::set_size(uint32_t width, uint32_t height) { glfwSetWindowSize(window_, int(width), int(height)); }
void Window::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
void Window::iconify() { glfwIconifyWindow(window_); }
void Window::restore() { glfwRestoreWindow(window_); }

FrameInput Window::take_input() {
  glm::dvec2 cursor;
  glfwGetCursorPos(window_, &cursor.x, &cursor.y);
  FrameInput out = std::move(input_);
  input_ = {};
  out.cursor = cursor;
  out.cursor_delta = have_cursor_ ? cursor - last_cursor_ : glm::dvec2(0.0);
  last_cursor_ = cursor;
  have_cursor_ = true;
  out.left = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  out.middle = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  out.right = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  out.shift = key_down(GLFW_KEY_LEFT_SHIFT) || key_down(GLFW_KEY_RIGHT_SHIFT);
  return out;
}

void Window::on_key(GLFWwindow* w, int key, int, int action, int) {
  if (action == GLFW_PRESS) static_cast<Window*>(glfwGetWindowUserPointer(w))->input_.keys_pressed.push_back(key);
}

void Window::on_scroll(GLFWwindow* w, double, double dy) {
  static_cast<Window*>(glfwGetWindowUserPointer(w))->input_.wheel += dy;
}

void Window::on_drop(GLFWwindow* w, int count, const char** paths) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  for (int i = 0; i < count; ++i) self->input_.dropped_files.emplace_back(paths[i]);
}

}  // namespace vkrt::view
