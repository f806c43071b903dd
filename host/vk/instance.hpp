// The Vulkan instance, with the validation layers and a debug messenger that
// records every validation warning and error (tests fail on any of them).
#pragma once
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace vkrt {

class Instance {
 public:
  // `extensions`: instance extensions beyond debug utils (a window
  // system's surface extensions); each must be available.
  explicit Instance(bool validation, const std::vector<std::string>& extensions = {});
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance get() const { return instance_; }
  bool validation() const { return messenger_ != VK_NULL_HANDLE; }
  std::vector<VkPhysicalDevice> physical_devices() const;

  // Validation messages recorded since the last call.
  std::vector<std::string> take_validation_messages();

  void record_message(std::string message);

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
};

// Validation messages recorded by every Instance of this process so far.
size_t validation_messages_in_process();

// True when VKRT_VALIDATION=1 is set in the environment (tools/test sets it).
bool validation_requested_by_environment();

}  // namespace vkrt
