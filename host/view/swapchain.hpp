// The window's swapchain and the overlay's render pass over its images.
// A frame blits the display image into a swapchain image (TRANSFER_DST),
// draws the overlay on it (the render pass loads it and leaves it in
// PRESENT_SRC) and presents. Recreated on resize and after minimise.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/context.hpp"

namespace vkrt::view {

// "fifo", "mailbox", "immediate"; throws vkrt::Error otherwise.
VkPresentModeKHR parse_present_mode(const std::string& name);
std::string present_mode_name(VkPresentModeKHR mode);

class Swapchain {
 public:
  // `requested`: the present mode to use when the surface supports it
  // (FIFO, which every surface supports, otherwise, with a message).
  Swapchain(Context& context, VkPresentModeKHR requested);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // (Re)creates the swapchain for `window_extent` (the surface's own extent
  // wins where it has one). Waits for the device to be idle first. Returns
  // false when the extent is 0 x 0 (minimised): there is then no swapchain.
  bool recreate(VkExtent2D window_extent);
  bool valid() const { return swapchain_ != VK_NULL_HANDLE; }

  VkSwapchainKHR get() const { return swapchain_; }
  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  // The window extent of the last recreate(): a different one means the
  // window changed (the surface's own extent may differ from the window's).
  VkExtent2D made_for() const { return made_for_; }
  VkPresentModeKHR present_mode() const { return present_mode_; }
  uint32_t image_count() const { return uint32_t(images_.size()); }
  uint32_t min_image_count() const { return min_image_count_; }
  VkImage image(uint32_t i) const { return images_[i]; }
  VkFramebuffer framebuffer(uint32_t i) const { return framebuffers_[i]; }
  // Signalled by the frame that draws image i, waited on by its present.
  VkSemaphore render_finished(uint32_t i) const { return render_finished_[i]; }
  VkRenderPass overlay_pass() const { return render_pass_; }
  // Whether the images can be copied from (window screenshots).
  bool readable() const { return readable_; }

 private:
  void destroy_images();
  Context& context_;
  VkPresentModeKHR requested_;
  VkPresentModeKHR present_mode_ = VK_PRESENT_MODE_FIFO_KHR;
  VkSurfaceFormatKHR surface_format_{};
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  VkExtent2D made_for_{0, 0};
  uint32_t min_image_count_ = 2;
  bool readable_ = false;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkFramebuffer> framebuffers_;
  std::vector<VkSemaphore> render_finished_;
};

}  // namespace vkrt::view
