#include "vk/device_info.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <sstream>

#include "vk/vk_check.hpp"

namespace vkrt {
namespace {

std::string version_string(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

const char* type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

}  // namespace

bool has_extension(VkPhysicalDevice device, const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> exts(count);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, exts.data()));
  return std::any_of(exts.begin(), exts.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

int preference(const DeviceInfo& d) {
  if (d.type == "discrete") return 0;
  if (d.type == "integrated") return 1;
  if (d.type == "virtual") return 2;
  return 3;
}

}  // namespace

std::vector<std::string> DeviceInfo::missing_required() const {
  std::vector<std::string> missing;
  if (api_version_raw < VK_API_VERSION_1_2) missing.push_back("Vulkan 1.2 (device has " + api_version + ")");
  if (compute_queue_family == UINT32_MAX) missing.push_back("a compute queue");
  if (!subgroup_basic) missing.push_back("subgroupSupportedOperations BASIC in compute");
  if (!subgroup_arithmetic) missing.push_back("subgroupSupportedOperations ARITHMETIC in compute");
  if (!subgroup_ballot) missing.push_back("subgroupSupportedOperations BALLOT in compute");
  if (!window_lacks.empty()) missing.push_back(window_lacks);
  return missing;
}

DeviceInfo describe_device(VkPhysicalDevice device, uint32_t index) {
  DeviceInfo info;
  info.handle = device;
  info.index = index;

  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceFloatControlsProperties floats{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FLOAT_CONTROLS_PROPERTIES};
  subgroup.pNext = &driver;
  floats.pNext = &subgroup;
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &floats;
  vkGetPhysicalDeviceProperties2(device, &props);
  const auto& p = props.properties;

  info.name = p.deviceName;
  info.type = type_name(p.deviceType);
  info.discrete = p.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU;
  info.api_version_raw = p.apiVersion;
  info.api_version = version_string(p.apiVersion);
  info.driver_name = driver.driverName;
  info.driver_info = driver.driverInfo;
  for (uint8_t byte : p.pipelineCacheUUID) {
    const char* hex = "0123456789abcdef";
    info.pipeline_cache_uuid += hex[byte >> 4];
    info.pipeline_cache_uuid += hex[byte & 15];
  }
  info.timestamp_period_ns = p.limits.timestampPeriod;
  info.max_workgroup_count_x = p.limits.maxComputeWorkGroupCount[0];
  info.max_storage_buffer_range = p.limits.maxStorageBufferRange;
  info.max_image_dimension_2d = p.limits.maxImageDimension2D;
  info.subgroup_size = subgroup.subgroupSize;
  bool compute = subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT;
  info.subgroup_basic = compute && (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_BASIC_BIT);
  info.subgroup_arithmetic = compute && (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_ARITHMETIC_BIT);
  info.subgroup_vote = compute && (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_VOTE_BIT);
  info.subgroup_ballot = compute && (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_BALLOT_BIT);
  info.subgroup_shuffle = compute && (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_SHUFFLE_BIT);
  info.denorm_flush_to_zero_f32 = floats.shaderDenormFlushToZeroFloat32;
  info.signed_zero_inf_nan_preserve_f32 = floats.shaderSignedZeroInfNanPreserveFloat32;

  VkPhysicalDeviceFeatures features{};
  vkGetPhysicalDeviceFeatures(device, &features);
  info.shader_int64 = features.shaderInt64;
  info.ray_query = has_extension(device, VK_KHR_RAY_QUERY_EXTENSION_NAME) &&
                   has_extension(device, VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME) &&
                   has_extension(device, VK_KHR_DEFERRED_HOST_OPERATIONS_EXTENSION_NAME);

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, families.data());
  for (uint32_t i = 0; i < family_count; ++i) {
    if (!(families[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) continue;
    // Prefer a family with timestamps; keep the first compute family otherwise.
    if (info.compute_queue_family == UINT32_MAX || (info.timestamp_valid_bits == 0 && families[i].timestampValidBits)) {
      info.compute_queue_family = i;
      info.timestamp_valid_bits = families[i].timestampValidBits;
    }
  }

  VkPhysicalDeviceMemoryProperties memory{};
  vkGetPhysicalDeviceMemoryProperties(device, &memory);
  for (uint32_t i = 0; i < memory.memoryHeapCount; ++i)
    if (memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      info.device_local_bytes += memory.memoryHeaps[i].size;
  return info;
}

DeviceInfo select_device(const std::vector<DeviceInfo>& devices, const std::string& selector) {
  std::ostringstream report;
  if (devices.empty()) throw Error("no Vulkan devices found (install mesa-vulkan-drivers for lavapipe)");
  for (const auto& d : devices) {
    report << "\n  [" << d.index << "] " << d.name << " (" << d.type << ", " << d.driver_name << ")";
    auto missing = d.missing_required();
    for (const auto& m : missing) report << "\n      lacks " << m;
  }

  std::vector<const DeviceInfo*> candidates;
  bool is_index = !selector.empty() && std::all_of(selector.begin(), selector.end(), ::isdigit);
  for (const auto& d : devices) {
    if (selector.empty() || (is_index && std::to_string(d.index) == selector) ||
        (!is_index && lower(d.name).find(lower(selector)) != std::string::npos))
      candidates.push_back(&d);
  }
  if (candidates.empty())
    throw Error("no Vulkan device matches --device '" + selector + "'; devices:" + report.str());

  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const DeviceInfo* a, const DeviceInfo* b) { return preference(*a) < preference(*b); });
  for (const DeviceInfo* d : candidates)
    if (d->missing_required().empty()) return *d;
  throw Error("no usable Vulkan device" + (selector.empty() ? std::string() : " matching '" + selector + "'") +
              "; devices:" + report.str());
}

}  // namespace vkrt
