// GPU timing with timestamp queries. Record reset(), then mark(name) after
// each pass; after the submission finished, pass_ms() gives each pass's time
// (from the previous mark) in milliseconds. Devices without timestamps give
// an empty result (available() == false).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/context.hpp"

namespace vkrt {

class GpuTimer {
 public:
  GpuTimer(Context& context, uint32_t max_marks);
  ~GpuTimer();
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;

  bool available() const { return pool_ != VK_NULL_HANDLE; }
  void reset(VkCommandBuffer cmd);            // also writes the start mark
  void mark(VkCommandBuffer cmd, std::string name);
  std::vector<std::pair<std::string, double>> pass_ms() const;
  double total_ms() const;

 private:
  Context& context_;
  VkQueryPool pool_ = VK_NULL_HANDLE;
  uint32_t max_marks_ = 0;
  std::vector<std::string> names_;  // names_[0] = "start"
};

}  // namespace vkrt
