// A Vulkan compute context: instance, chosen device, one queue and a command
// pool; headless by default, or with a window surface it can present to.
// Owns everything it creates (RAII).
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <typeindex>
#include <vector>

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
  // false: leave bufferDeviceAddress off even where the device has it (and
  // so ray query), as on a device without it: the tests run the binding
  // paths (the LBVH passes', the traversal's) this way.
  bool device_addresses = true;
  // Windowed use (vkrt view): the instance extensions the window system needs
  // (glfwGetRequiredInstanceExtensions) and a function that makes the
  // window's surface once the instance exists. The context then picks a
  // device with a queue family that can compute, draw (the overlay) and
  // present to that surface, enables VK_KHR_swapchain, and owns the surface.
  std::vector<std::string> instance_extensions;
  std::function<VkSurfaceKHR(VkInstance)> create_surface;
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
  uint32_t queue_family() const { return queue_family_; }
  VkSurfaceKHR surface() const { return surface_; }  // VK_NULL_HANDLE when headless
  const DeviceInfo& info() const { return info_; }
  Instance& instance() { return *instance_; }
  bool int64_enabled() const { return int64_enabled_; }
  // The options that make another headless Context on the same physical
  // device with the same features (no window; the device by its index):
  // the kernel cache's warm-up compiles (gpu/kernel_cache.hpp).
  const ContextOptions& device_options() const { return device_options_; }
  // True when options.ray_query was set and the device has everything it needs.
  bool ray_query_enabled() const { return ray_query_enabled_; }
  // bufferDeviceAddress is on (Vulkan 1.2 devices that support it): storage
  // buffers get device addresses (Buffer::device_address()).
  bool device_addresses_enabled() const { return device_addresses_enabled_; }

  // Records commands with `record`, submits them and waits (with a timeout,
  // VKRT_FENCE_TIMEOUT_S, default 600 s: a hung dispatch is an error, not a hang).
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

  // Names a Vulkan object for validation messages (VK_EXT_debug_utils, on
  // when the validation layers are); does nothing otherwise.
  void name_object(uint64_t handle, VkObjectType type, const std::string& name) const;

  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                       VkMemoryPropertyFlags preferred = 0) const;

  // One T per Context, made on first use as T(*this) and kept until the
  // Context is destroyed (before its device): the passes whose pipelines
  // every call would otherwise create again (LbvhBuilder, WideEncodePass).
  // Main thread only.
  template <typename T>
  T& per_context() {
    std::shared_ptr<void>& slot = per_context_[std::type_index(typeid(T))];
    if (!slot) slot = std::make_shared<T>(*this);
    return *static_cast<T*>(slot.get());
  }

 private:
  void create_device(const ContextOptions& options);
  std::map<std::type_index, std::shared_ptr<void>> per_context_;
  ContextOptions device_options_;
  std::unique_ptr<Instance> instance_;
  DeviceInfo info_;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties memory_{};
  bool int64_enabled_ = false;
  bool ray_query_enabled_ = false;
  bool device_addresses_enabled_ = false;
};

// The device memory vkrt plans with: the device-local heaps, or
// VKRT_DEVICE_MEMORY_BUDGET bytes when that is set and smaller (a GPU
// shared with other work; the tests). Throws naming the variable when it is
// not a positive integer.
uint64_t device_memory_budget(const Context& context);

}  // namespace vkrt
