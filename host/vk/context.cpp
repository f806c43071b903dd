#include "vk/context.hpp"

#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "vk/vk_check.hpp"

namespace vkrt {
namespace {

uint64_t fence_timeout_ns() {
  const char* value = std::getenv("VKRT_FENCE_TIMEOUT_S");
  double seconds = value ? std::atof(value) : 600.0;
  if (!(seconds > 0)) seconds = 600.0;
  return uint64_t(seconds * 1e9);
}

struct UniqueCommandBuffer {
  VkDevice device;
  VkCommandPool pool;
  VkCommandBuffer cmd;
  ~UniqueCommandBuffer() {
    if (!device_work_abandoned()) vkFreeCommandBuffers(device, pool, 1, &cmd);
  }
};

struct UniqueFence {
  VkDevice device;
  VkFence fence;
  ~UniqueFence() {
    if (!device_work_abandoned()) vkDestroyFence(device, fence, nullptr);
  }
};

// Windowed contexts: the first queue family of `device` that computes,
// draws (the overlay) and presents to `surface`, or why there is none.
void find_present_family(DeviceInfo& d, VkSurfaceKHR surface) {
  if (!has_extension(d.handle, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) {
    d.window_lacks = "VK_KHR_swapchain (presentation to a window)";
    return;
  }
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(d.handle, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(d.handle, &count, families.data());
  const VkQueueFlags needed = VK_QUEUE_COMPUTE_BIT | VK_QUEUE_GRAPHICS_BIT;
  for (uint32_t i = 0; i < count; ++i) {
    VkBool32 present = VK_FALSE;
    VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(d.handle, i, surface, &present));
    if ((families[i].queueFlags & needed) == needed && present) {
      d.present_queue_family = i;
      d.timestamp_valid_bits = families[i].timestampValidBits;
      return;
    }
  }
  d.window_lacks = "a queue family that computes, draws and presents to the window";
}

}  // namespace

Context::Context(const ContextOptions& options) {
  instance_ = std::make_unique<Instance>(options.validation || validation_requested_by_environment(),
                                         options.instance_extensions);
  if (instance_->validation())
    set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_->get(), "vkSetDebugUtilsObjectNameEXT"));
  if (options.create_surface) {
    surface_ = options.create_surface(instance_->get());
    CHECK_MSG(surface_ != VK_NULL_HANDLE, "create_surface returned no surface");
  }
  // From here on the destructor does not run if a step throws: release the
  // surface and instance by hand (instance_ is a unique_ptr and goes itself).
  try {
    create_device(options);
  } catch (...) {
    if (surface_) vkDestroySurfaceKHR(instance_->get(), surface_, nullptr);
    throw;
  }
}

void Context::create_device(const ContextOptions& options) {
  std::vector<DeviceInfo> devices;
  auto handles = instance_->physical_devices();
  for (uint32_t i = 0; i < handles.size(); ++i) {
    devices.push_back(describe_device(handles[i], i));
    if (surface_) find_present_family(devices.back(), surface_);
  }
  info_ = select_device(devices, options.device);
  queue_family_ = surface_ ? info_.present_queue_family : info_.compute_queue_family;
  device_options_.validation = instance_->validation();
  device_options_.device = std::to_string(info_.index);
  device_options_.ray_query = options.ray_query;
  device_options_.device_addresses = options.device_addresses;

  float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.features.shaderInt64 = info_.shader_int64;
  int64_enabled_ = info_.shader_int64;

  // Ray query (options.ray_query): acceleration structures, ray query and
  // bufferDeviceAddress, chained only when the device supports all of them.
  std::vector<const char*> extensions;
  if (surface_) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  VkPhysicalDeviceVulkan12Features features12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceAccelerationStructureFeaturesKHR as_features{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_FEATURES_KHR};
  VkPhysicalDeviceRayQueryFeaturesKHR ray_query_features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_QUERY_FEATURES_KHR};
  if (options.ray_query && options.device_addresses && info_.ray_query &&
      info_.api_version_raw >= VK_API_VERSION_1_2) {
    features12.pNext = &as_features;
    as_features.pNext = &ray_query_features;
    VkPhysicalDeviceFeatures2 supported{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    supported.pNext = &features12;
    vkGetPhysicalDeviceFeatures2(info_.handle, &supported);
    if (features12.bufferDeviceAddress && as_features.accelerationStructure && ray_query_features.rayQuery) {
      features12 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
      as_features = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_FEATURES_KHR};
      ray_query_features = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_QUERY_FEATURES_KHR};
      features12.bufferDeviceAddress = VK_TRUE;
      as_features.accelerationStructure = VK_TRUE;
      ray_query_features.rayQuery = VK_TRUE;
      features.pNext = &features12;
      features12.pNext = &as_features;
      as_features.pNext = &ray_query_features;
      extensions.insert(extensions.end(), {VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME,
                                           VK_KHR_RAY_QUERY_EXTENSION_NAME,
                                           VK_KHR_DEFERRED_HOST_OPERATIONS_EXTENSION_NAME});
      ray_query_enabled_ = true;
    }
  }
  // bufferDeviceAddress (core in Vulkan 1.2) on its own, for the traversal's
  // loads through device addresses (docs/traversal.md), when supported.
  if (!ray_query_enabled_ && options.device_addresses && info_.api_version_raw >= VK_API_VERSION_1_2) {
    VkPhysicalDeviceVulkan12Features supported12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceFeatures2 supported{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    supported.pNext = &supported12;
    vkGetPhysicalDeviceFeatures2(info_.handle, &supported);
    if (supported12.bufferDeviceAddress) {
      features12 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
      features12.bufferDeviceAddress = VK_TRUE;
      features.pNext = &features12;
    }
  }
  device_addresses_enabled_ = features12.bufferDeviceAddress == VK_TRUE;

  VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  device_info.pNext = &features;
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  device_info.enabledExtensionCount = uint32_t(extensions.size());
  device_info.ppEnabledExtensionNames = extensions.data();
  VK_CHECK(vkCreateDevice(info_.handle, &device_info, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pool_info.queueFamilyIndex = queue_family_;
  VkResult result = vkCreateCommandPool(device_, &pool_info, nullptr, &command_pool_);
  if (result != VK_SUCCESS) {
    vkDestroyDevice(device_, nullptr);
    VK_CHECK(result);
  }
  vkGetPhysicalDeviceMemoryProperties(info_.handle, &memory_);
}

Context::~Context() {
  if (device_work_abandoned()) {  // the device may still be busy: left to the process's exit
    for (auto& [type, object] : per_context_) new std::shared_ptr<void>(std::move(object));  // never destroyed
    return;
  }
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    per_context_.clear();  // their pipelines go before the device
    vkDestroyCommandPool(device_, command_pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (surface_) vkDestroySurfaceKHR(instance_->get(), surface_, nullptr);
}

void Context::name_object(uint64_t handle, VkObjectType type, const std::string& name) const {
  if (!set_object_name_ || handle == 0) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name.c_str();
  VK_CHECK(set_object_name_(device_, &info));
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = command_pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
  UniqueCommandBuffer guard{device_, command_pool_, cmd};

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));

  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device_, &fence_info, nullptr, &fence));
  UniqueFence fence_guard{device_, fence};

  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  VK_CHECK(vkQueueSubmit(queue_, 1, &submit, fence));
  VkResult waited = vkWaitForFences(device_, 1, &fence, VK_TRUE, fence_timeout_ns());
  if (waited == VK_TIMEOUT) {
    // The work is still pending: unwinding must not free the buffers,
    // descriptor sets and this command buffer while the device may use
    // them, so every wrapper leaves its objects to the process's exit.
    abandon_device_work();
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", double(fence_timeout_ns()) / 1e9);
    throw DeviceFault(DeviceFault::Kind::Timeout, std::string("GPU work did not finish within VKRT_FENCE_TIMEOUT_S (") +
                                                      limit + " s; default 600)");
  }
  VK_CHECK(waited);
}

uint32_t Context::memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                              VkMemoryPropertyFlags preferred) const {
  for (int pass = 0; pass < 2; ++pass) {
    VkMemoryPropertyFlags wanted = pass == 0 ? (required | preferred) : required;
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
      if ((type_bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  }
  throw Error("no Vulkan memory type with the required properties");
}

uint64_t device_memory_budget(const Context& context) {
  const uint64_t heaps = context.info().device_local_bytes;
  const char* value = std::getenv("VKRT_DEVICE_MEMORY_BUDGET");
  if (!value || !*value) return heaps;
  char* end = nullptr;
  const unsigned long long budget = std::strtoull(value, &end, 10);
  if (*end != '\0' || budget == 0 || value[0] == '-')
    throw Error(std::string("VKRT_DEVICE_MEMORY_BUDGET must be a positive number of bytes, not '") + value + "'");
  return std::min<uint64_t>(heaps, budget);
}

}  // namespace vkrt
