// A headless Vulkan compute context: instance, chosen device, one compute
// queue and a command pool. Owns everything it creates (RAII).
#pragma once
#include <functional>
#include <memory>
#include <string>

#include <vulkan/vulkan.h>

#include "vk/device_info.hpp"
#include "vk/instance.hpp"

namespace vkrt {

struct ContextOptions {
  bool validation = false;  // also on when VKRT_VALIDATION=1
  std::string device;       // --device NAME|INDEX; empty = prefer a discrete GPU
  // Enable VK_KHR_acceleration_structure + VK_KHR_ray_query (+ deferred host
  // operations, bufferDeviceAddress) when the device supports them; see
  // Context::ray_query_enabled().
  bool ray_query = false;
};

class Context {
 public:
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkDevice device() const { return device_; }
  VkPhysicalDevice physical_device() const { return info_.handle; }
  VkQueue queue() const { return queue_; }
  const DeviceInfo& info() const { return info_; }
  Instance& instance() { return *instance_; }
  bool int64_enabled() const { return int64_enabled_; }
  // True when options.ray_query was set and the device has everything it needs.
  bool ray_query_enabled() const { return ray_query_enabled_; }

  // Records commands with `record`, submits them and waits (with a timeout,
  // VKRT_FENCE_TIMEOUT_S, default 600 s: a hung dispatch is an error, not a hang).
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                       VkMemoryPropertyFlags preferred = 0) const;

 private:
  std::unique_ptr<Instance> instance_;
  DeviceInfo info_;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties memory_{};
  bool int64_enabled_ = false;
  bool ray_query_enabled_ = false;
};

}  // namespace vkrt
