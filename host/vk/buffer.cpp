#include "vk/buffer.hpp"

#include <utility>

#include "vk/vk_check.hpp"

namespace vkrt {

Buffer::Buffer(Context& context, VkDeviceSize bytes, VkBufferUsageFlags usage, MemoryKind kind)
    : device_(context.device()), size_(bytes) {
  // Every storage buffer gets a device address where the device has them
  // (the traversal's and the LBVH passes' address loads), and may then be
  // larger than maxStorageBufferRange: ComputePipeline::bind refuses to bind
  // such a buffer, with the sizes. Without addresses it could never be
  // used, so it is refused here.
  if ((usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) && context.device_addresses_enabled())
    usage |= VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  const bool addressed = (usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT) != 0;
  if (bytes > context.info().max_storage_buffer_range && (usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) && !addressed)
    throw Error("buffer of " + std::to_string(bytes) + " bytes exceeds the device's maxStorageBufferRange of " +
                std::to_string(context.info().max_storage_buffer_range) + " and the device has no buffer device "
                "addresses to reach it otherwise");
  const bool has_address = (usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT) != 0;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = bytes == 0 ? 16 : bytes;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VK_CHECK(vkCreateBuffer(device_, &info, nullptr, &buffer_));

  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(device_, buffer_, &req);
  VkMemoryAllocateFlagsInfo address_flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
  address_flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.pNext = has_address ? &address_flags : nullptr;
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex =
      kind == MemoryKind::DeviceLocal
          ? context.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)
          : context.memory_type(req.memoryTypeBits,
                                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                                VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
  VkResult result = vkAllocateMemory(device_, &alloc, nullptr, &memory_);
  if (result != VK_SUCCESS) {
    release();
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
      throw DeviceFault(DeviceFault::Kind::OutOfMemory,
                        "out of memory allocating a buffer of " + std::to_string(bytes) + " bytes");
    VK_CHECK(result);
  }
  VkResult bound = vkBindBufferMemory(device_, buffer_, memory_, 0);
  if (bound == VK_SUCCESS && kind == MemoryKind::HostVisible)
    bound = vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_);
  if (bound != VK_SUCCESS) {
    release();  // the destructor does not run for a throwing constructor
    VK_CHECK(bound);
  }
  if (has_address) {
    VkBufferDeviceAddressInfo info{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    info.buffer = buffer_;
    address_ = vkGetBufferDeviceAddress(device_, &info);
  }
}

Buffer::~Buffer() { release(); }

Buffer::Buffer(Buffer&& other) noexcept { *this = std::move(other); }

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, nullptr);
    address_ = std::exchange(other.address_, 0);
  }
  return *this;
}

void Buffer::release() {
  if (device_work_abandoned()) return;  // a fence timed out: the device may still use it
  if (device_ == VK_NULL_HANDLE) return;
  if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);  // unmaps implicitly
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
  address_ = 0;
}

void upload_bytes(Context& context, const Buffer& dst, const void* data, VkDeviceSize bytes) {
  CHECK(bytes <= dst.size());
  Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::HostVisible);
  std::memcpy(staging.mapped(), data, bytes);
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, 0, bytes};
    vkCmdCopyBuffer(cmd, staging.get(), dst.get(), 1, &region);
  });
}

void download_bytes(Context& context, const Buffer& src, void* data, VkDeviceSize bytes) {
  CHECK(bytes <= src.size());
  Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::HostVisible);
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    compute_barrier(cmd);  // earlier submissions' shader writes -> this copy
    VkBufferCopy region{0, 0, bytes};
    vkCmdCopyBuffer(cmd, src.get(), staging.get(), 1, &region);
    host_read_barrier(cmd);
  });
  std::memcpy(data, staging.mapped(), bytes);
}

void host_read_barrier(VkCommandBuffer cmd) {
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0, nullptr, 0, nullptr);
}

void compute_barrier(VkCommandBuffer cmd) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                          VK_ACCESS_TRANSFER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &barrier, 0,
                       nullptr, 0, nullptr);
}

}  // namespace vkrt
