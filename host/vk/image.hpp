// A 2D VkImage with its own memory and one view (RAII), for storage images
// that compute shaders read and write in VK_IMAGE_LAYOUT_GENERAL, and the
// layout transitions and copies around them.
#pragma once
#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

#include "vk/context.hpp"

namespace vkrt {

class Image2D {
 public:
  Image2D() = default;
  // Device-local, optimal tiling, one mip level; `name` is given to the
  // image and its views (VK_EXT_debug_utils) so validation messages say
  // which. `storage_format` (a format of the same size, e.g. R8G8B8A8_UINT
  // for an R8G8B8A8_UNORM image): the image is made with a mutable format
  // and a second view of that format, the one shaders write through.
  Image2D(Context& context, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
          const std::string& name, VkFormat storage_format = VK_FORMAT_UNDEFINED);
  ~Image2D();
  Image2D(Image2D&& other) noexcept;
  Image2D& operator=(Image2D&& other) noexcept;
  Image2D(const Image2D&) = delete;
  Image2D& operator=(const Image2D&) = delete;

  VkImage get() const { return image_; }
  VkImageView view() const { return view_; }
  // The view storage-image bindings use: the storage format's, else view().
  VkImageView storage_view() const { return storage_view_ ? storage_view_ : view_; }
  VkFormat format() const { return format_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  VkExtent2D extent() const { return {width_, height_}; }
  explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkImage image_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkImageView storage_view_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  uint32_t width_ = 0, height_ = 0;
};

// Records a layout transition of a whole colour image with the given
// stages and accesses on both sides.
void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                   VkPipelineStageFlags src_stage, VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
                   VkAccessFlags dst_access);

// Copies rows [first_row, first_row + rows) of an image in GENERAL layout
// into a host buffer (waits): `bytes_per_pixel` must match the format.
void download_image_rows(Context& context, const Image2D& image, uint32_t first_row, uint32_t rows,
                         uint32_t bytes_per_pixel, void* out);
// The other way: host rows into an image in GENERAL layout (waits).
void upload_image_rows(Context& context, const Image2D& image, uint32_t first_row, uint32_t rows,
                       uint32_t bytes_per_pixel, const void* data);

}  // namespace vkrt
