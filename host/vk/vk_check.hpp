// VK_CHECK(expr): throws vkrt::Error naming the VkResult, the expression,
// the file and the line when a Vulkan call does not return VK_SUCCESS.
#pragma once
#include <vulkan/vulkan.h>

#include "check.hpp"

namespace vkrt {

// A fault of the device rather than of the input: it lost the device, ran
// out of memory, or did not finish its work in time. fail_vk throws it for
// VK_ERROR_DEVICE_LOST and the out-of-memory results; Context::submit_and_wait
// for a fence timeout. The CLI gives each kind its exit code (main.cpp).
struct DeviceFault : Error {
  enum class Kind { DeviceLost, OutOfMemory, Timeout } kind;
  DeviceFault(Kind k, const std::string& what) : Error(what), kind(k) {}
};

// After a fence timeout the device may still be using every buffer, image
// and pipeline: from then on the RAII wrappers leave their Vulkan objects to
// the process's exit instead of destroying them while in use.
void abandon_device_work();
bool device_work_abandoned();

const char* vk_result_name(VkResult result);
[[noreturn]] void fail_vk(VkResult result, const char* expr, const char* file, int line);

}  // namespace vkrt

#define VK_CHECK(expr)                                                          \
  do {                                                                          \
    VkResult vkrt_result_ = (expr);                                             \
    if (vkrt_result_ != VK_SUCCESS) ::vkrt::fail_vk(vkrt_result_, #expr, __FILE__, __LINE__); \
  } while (0)
