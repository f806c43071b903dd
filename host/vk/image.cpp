#include "vk/image.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include "vk/buffer.hpp"
#include "vk/vk_check.hpp"

namespace vkrt {

namespace {

VkImageView make_view(VkDevice device, VkImage image, VkFormat format, VkImageView& out) {
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = image;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  VkResult result = vkCreateImageView(device, &view, nullptr, &out);
  return result == VK_SUCCESS ? out : VK_NULL_HANDLE;
}

}  // namespace

Image2D::Image2D(Context& context, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
                 const std::string& name, VkFormat storage_format)
    : device_(context.device()), format_(format), width_(width), height_(height) {
  CHECK(width > 0 && height > 0);
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  if (storage_format != VK_FORMAT_UNDEFINED) info.flags = VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkResult result = vkCreateImage(device_, &info, nullptr, &image_);
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
    throw DeviceFault(DeviceFault::Kind::OutOfMemory, "out of memory creating the " + std::to_string(width) + "x" +
                                                          std::to_string(height) + " image '" + name + "'");
  VK_CHECK(result);

  VkMemoryRequirements req{};
  vkGetImageMemoryRequirements(device_, image_, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = context.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  result = vkAllocateMemory(device_, &alloc, nullptr, &memory_);
  if (result != VK_SUCCESS) {
    release();
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
      throw Error("out of device memory for the image '" + name + "' (" + std::to_string(req.size) + " bytes)");
    VK_CHECK(result);
  }
  result = vkBindImageMemory(device_, image_, memory_, 0);
  if (result == VK_SUCCESS && !make_view(device_, image_, format, view_)) result = VK_ERROR_INITIALIZATION_FAILED;
  if (result == VK_SUCCESS && storage_format != VK_FORMAT_UNDEFINED &&
      !make_view(device_, image_, storage_format, storage_view_))
    result = VK_ERROR_INITIALIZATION_FAILED;
  if (result != VK_SUCCESS) {
    release();  // the destructor does not run for a throwing constructor
    VK_CHECK(result);
  }
  context.name_object(uint64_t(image_), VK_OBJECT_TYPE_IMAGE, name);
  context.name_object(uint64_t(view_), VK_OBJECT_TYPE_IMAGE_VIEW, name + " view");
  context.name_object(uint64_t(storage_view_), VK_OBJECT_TYPE_IMAGE_VIEW, name + " storage view");
}

Image2D::~Image2D() { release(); }

Image2D::Image2D(Image2D&& other) noexcept { *this = std::move(other); }

Image2D& Image2D::operator=(Image2D&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    image_ = std::exchange(other.image_, VK_NULL_HANDLE);
    view_ = std::exchange(other.view_, VK_NULL_HANDLE);
    storage_view_ = std::exchange(other.storage_view_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    format_ = std::exchange(other.format_, VK_FORMAT_UNDEFINED);
    width_ = std::exchange(other.width_, 0);
    height_ = std::exchange(other.height_, 0);
  }
  return *this;
}

void Image2D::release() {
  if (device_work_abandoned()) return;  // a fence timed out: the device may still use it
  if (device_ == VK_NULL_HANDLE) return;
  if (view_) vkDestroyImageView(device_, view_, nullptr);
  if (storage_view_) vkDestroyImageView(device_, storage_view_, nullptr);
  if (image_) vkDestroyImage(device_, image_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);
  view_ = VK_NULL_HANDLE;
  storage_view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
}

void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                   VkPipelineStageFlags src_stage, VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
                   VkAccessFlags dst_access) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

namespace {

// Rows [first_row, first_row + rows) of a colour image.
VkBufferImageCopy row_region(const Image2D& image, uint32_t first_row, uint32_t rows) {
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageOffset = {0, int32_t(first_row), 0};
  region.imageExtent = {image.width(), rows, 1};
  return region;
}

// Earlier shader and transfer writes of the image -> a copy that `access`es
// it (the image stays in GENERAL).
void before_copy(VkCommandBuffer cmd, const Image2D& image, VkAccessFlags access) {
  image_barrier(cmd, image.get(), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, access);
}

}  // namespace

void download_image_rows(Context& context, const Image2D& image, uint32_t first_row, uint32_t rows,
                         uint32_t bytes_per_pixel, void* out) {
  CHECK(first_row + rows <= image.height());
  if (rows == 0) return;
  VkDeviceSize bytes = VkDeviceSize(image.width()) * rows * bytes_per_pixel;
  Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::HostVisible);
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    before_copy(cmd, image, VK_ACCESS_TRANSFER_READ_BIT);
    VkBufferImageCopy region = row_region(image, first_row, rows);
    vkCmdCopyImageToBuffer(cmd, image.get(), VK_IMAGE_LAYOUT_GENERAL, staging.get(), 1, &region);
    host_read_barrier(cmd);
  });
  std::memcpy(out, staging.mapped(), bytes);
}

void upload_image_rows(Context& context, const Image2D& image, uint32_t first_row, uint32_t rows,
                       uint32_t bytes_per_pixel, const void* data) {
  CHECK(first_row + rows <= image.height());
  if (rows == 0) return;
  VkDeviceSize bytes = VkDeviceSize(image.width()) * rows * bytes_per_pixel;
  Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::HostVisible);
  std::memcpy(staging.mapped(), data, bytes);
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    before_copy(cmd, image, VK_ACCESS_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region = row_region(image, first_row, rows);
    vkCmdCopyBufferToImage(cmd, staging.get(), image.get(), VK_IMAGE_LAYOUT_GENERAL, 1, &region);
    compute_barrier(cmd);
  });
}

}  // namespace vkrt
