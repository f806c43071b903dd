// Dear ImGui on the viewer's window: the GLFW and Vulkan backends
// (Debian's libimgui-dev 1.86), its font texture, and the draw into the
// swapchain image inside the overlay render pass. What the overlay shows
// and edits is overlay_panel.hpp's; this class is the plumbing.
#pragma once
#include <vulkan/vulkan.h>

#include "view/swapchain.hpp"
#include "view/window.hpp"
#include "vk/context.hpp"
#include "vk/unique_handle.hpp"

namespace vkrt::view {

class Overlay {
 public:
  // Installs ImGui's GLFW callbacks after the window's own (ImGui chains them).
  Overlay(Context& context, Window& window, const Swapchain& swapchain);
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  void swapchain_recreated(const Swapchain& swapchain);
  void begin_frame();  // ImGui::NewFrame; then the panel draws
  void end_frame();    // ImGui::Render
  // Records the overlay render pass on swapchain image `image` (which the
  // blit left in TRANSFER_DST); the pass leaves it in PRESENT_SRC. With
  // `visible` false it draws nothing but still does the layout change.
  void record(VkCommandBuffer cmd, const Swapchain& swapchain, uint32_t image, bool visible) const;

  bool wants_mouse() const;
  bool wants_keyboard() const;

 private:
  // Each piece undoes itself, so that a constructor failing half-way
  // releases what it had made.
  struct ImGuiContextOwner {
    ImGuiContextOwner();
    ~ImGuiContextOwner();
  };
  struct GlfwBackend {
    explicit GlfwBackend(Window& window);
    ~GlfwBackend();
  };
  struct VulkanBackend {
    VulkanBackend(Context& context, VkDescriptorPool pool, const Swapchain& swapchain);
    ~VulkanBackend();
    Context& context;
  };
  UniqueHandle<VkDescriptorPool> pool_;
  ImGuiContextOwner imgui_;
  GlfwBackend glfw_;
  VulkanBackend vulkan_;
};

}  // namespace vkrt::view
