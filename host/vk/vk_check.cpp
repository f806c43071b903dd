#include "vk/vk_check.hpp"

#include <atomic>
#include <sstream>

namespace vkrt {

const char* vk_result_name(VkResult result) {
  switch (result) {
#define VKRT_CASE(x) case x: return #x;
    VKRT_CASE(VK_SUCCESS)
    VKRT_CASE(VK_NOT_READY)
    VKRT_CASE(VK_TIMEOUT)
    VKRT_CASE(VK_INCOMPLETE)
    VKRT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    VKRT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    VKRT_CASE(VK_ERROR_INITIALIZATION_FAILED)
    VKRT_CASE(VK_ERROR_DEVICE_LOST)
    VKRT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    VKRT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    VKRT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    VKRT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    VKRT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    VKRT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    VKRT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    VKRT_CASE(VK_ERROR_FRAGMENTED_POOL)
    VKRT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    VKRT_CASE(VK_ERROR_INVALID_SHADER_NV)
#undef VKRT_CASE
    default: return "VK_ERROR_(unknown)";
  }
}

namespace {
std::atomic<bool> abandoned{false};
}  // namespace

void abandon_device_work() { abandoned.store(true); }
bool device_work_abandoned() { return abandoned.load(); }

void fail_vk(VkResult result, const char* expr, const char* file, int line) {
  std::ostringstream s;
  s << "Vulkan call failed with " << vk_result_name(result) << " (" << int(result) << "): " << expr
    << " at " << file << ":" << line;
  if (result == VK_ERROR_DEVICE_LOST)
    throw DeviceFault(DeviceFault::Kind::DeviceLost, "the GPU device was lost (a driver reset or a hung dispatch): " + s.str());
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
    throw DeviceFault(DeviceFault::Kind::OutOfMemory, "out of memory: " + s.str());
  throw Error(s.str());
}

}  // namespace vkrt
