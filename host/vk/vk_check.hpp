// VK_CHECK(expr): throws vkrt::Error naming the VkResult, the expression,
// the file and the line when a Vulkan call does not return VK_SUCCESS.
#pragma once
#include <vulkan/vulkan.h>

#include "check.hpp"

namespace vkrt {

const char* vk_result_name(VkResult result);
[[noreturn]] void fail_vk(VkResult result, const char* expr, const char* file, int line);

}  // namespace vkrt

#define VK_CHECK(expr)                                                          \
  do {                                                                          \
    VkResult vkrt_result_ = (expr);                                             \
    if (vkrt_result_ != VK_SUCCESS) ::vkrt::fail_vk(vkrt_result_, #expr, __FILE__, __LINE__); \
  } while (0)
