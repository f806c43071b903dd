// What vkrt needs to know about a physical device: identity, driver, and the
// features vkrt uses (reported by `vkrt info`, checked at device creation).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace vkrt {

struct DeviceInfo {
  VkPhysicalDevice handle = VK_NULL_HANDLE;
  uint32_t index = 0;
  std::string name;
  std::string type;            // "discrete", "integrated", "cpu", ...
  bool discrete = false;
  std::string driver_name;     // e.g. "llvmpipe"
  std::string driver_info;     // e.g. "Mesa 25.0.7"
  std::string pipeline_cache_uuid;  // hex: the driver build's (compiled code is valid for it only)
  std::string api_version;     // "1.4.305"
  uint32_t api_version_raw = 0;
  uint32_t compute_queue_family = UINT32_MAX;  // UINT32_MAX: no compute queue
  uint32_t timestamp_valid_bits = 0;
  float timestamp_period_ns = 0;
  uint32_t subgroup_size = 0;
  bool subgroup_basic = false, subgroup_arithmetic = false, subgroup_ballot = false,
       subgroup_shuffle = false, subgroup_vote = false;
  bool shader_int64 = false;
  bool ray_query = false;                 // VK_KHR_ray_query, acceleration structures, deferred host ops
  bool denorm_flush_to_zero_f32 = false;
  bool signed_zero_inf_nan_preserve_f32 = false;
  uint32_t max_workgroup_count_x = 0;
  uint64_t max_storage_buffer_range = 0;
  uint32_t max_image_dimension_2d = 0;  // the widest and tallest 2D image (a render target)
  uint64_t device_local_bytes = 0;
  // Windowed contexts only: a queue family that computes, draws and presents
  // to the window's surface, or why the device cannot (then it is unusable).
  uint32_t present_queue_family = UINT32_MAX;
  std::string window_lacks;

  // Names of required features this device lacks (empty = usable).
  std::vector<std::string> missing_required() const;
};

DeviceInfo describe_device(VkPhysicalDevice device, uint32_t index);
bool has_extension(VkPhysicalDevice device, const char* name);

// Picks a device: `selector` is an index or a case-insensitive substring of
// the name; empty prefers a discrete GPU, then integrated, then any usable.
// Throws with every device and what it lacked when none fits.
DeviceInfo select_device(const std::vector<DeviceInfo>& devices, const std::string& selector);

}  // namespace vkrt
