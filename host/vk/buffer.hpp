// A VkBuffer with its own memory. Device-local buffers are filled and read
// through staging buffers (upload/download); host-visible ones are mapped.
#pragma once
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "vk/context.hpp"

namespace vkrt {

enum class MemoryKind { DeviceLocal, HostVisible };

class Buffer {
 public:
  Buffer() = default;
  // A zero-byte request allocates a 16-byte buffer so that it can be bound.
  // With VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT in `usage` the memory is
  // allocated for device addresses (device_address()); such buffers are
  // reached by address, not bound, so maxStorageBufferRange does not limit them.
  Buffer(Context& context, VkDeviceSize bytes, VkBufferUsageFlags usage, MemoryKind kind);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer get() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }  // HostVisible only
  VkDeviceAddress device_address() const { return address_; }  // SHADER_DEVICE_ADDRESS usage only
  // The address as shaders take it (GL_EXT_buffer_reference_uvec2): lo, hi.
  glm::uvec2 address_words() const { return glm::uvec2(uint32_t(address_), uint32_t(address_ >> 32)); }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
  VkDeviceAddress address_ = 0;
};

inline constexpr VkBufferUsageFlags STORAGE_USAGE = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                                    VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                                    VK_BUFFER_USAGE_TRANSFER_DST_BIT;

// A 16-byte storage buffer for a binding that a shader variant leaves
// unused (the address variants' node and triangle slots): the real buffer,
// reached by address, may exceed maxStorageBufferRange and so cannot be
// bound. One per Context.
struct PlaceholderBuffer {
  explicit PlaceholderBuffer(Context& context) : buffer(context, 16, STORAGE_USAGE, MemoryKind::DeviceLocal) {}
  Buffer buffer;
};
inline const Buffer& placeholder_buffer(Context& context) { return context.per_context<PlaceholderBuffer>().buffer; }

// Copies bytes into a device-local buffer through a staging buffer (waits).
void upload_bytes(Context& context, const Buffer& dst, const void* data, VkDeviceSize bytes);
// Copies the first `bytes` of a device buffer back to the host (waits).
void download_bytes(Context& context, const Buffer& src, void* data, VkDeviceSize bytes);

// A device-local storage buffer holding a copy of `data`.
template <typename T>
Buffer make_storage_buffer(Context& context, std::span<const T> data) {
  Buffer buffer(context, data.size_bytes(), STORAGE_USAGE, MemoryKind::DeviceLocal);
  if (!data.empty()) upload_bytes(context, buffer, data.data(), data.size_bytes());
  return buffer;
}

template <typename T>
std::vector<T> download(Context& context, const Buffer& src, size_t count) {
  std::vector<T> out(count);
  if (count) download_bytes(context, src, out.data(), count * sizeof(T));
  return out;
}

// Barrier between compute dispatches (and transfers) on storage buffers.
void compute_barrier(VkCommandBuffer cmd);
// Transfer and compute-shader writes to host-visible memory -> host reads after the fence.
void host_read_barrier(VkCommandBuffer cmd);

}  // namespace vkrt
