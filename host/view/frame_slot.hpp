// One frame in flight: its command buffer, fence, acquire semaphore,
// timestamps, and a host-visible copy of the render counters, plus what
// the frame recorded (read back when the slot is reused, or at exit).
#pragma once
#include <memory>

#include <vulkan/vulkan.h>

#include "interactive/frame_log.hpp"
#include "render_push.h"
#include "vk/buffer.hpp"
#include "vk/gpu_timer.hpp"
#include "vk/unique_handle.hpp"

namespace vkrt::view {

class FrameSlot {
 public:
  FrameSlot(Context& context, VkCommandPool pool, uint32_t index);
  FrameSlot(const FrameSlot&) = delete;
  FrameSlot& operator=(const FrameSlot&) = delete;

  VkCommandBuffer cmd() const { return cmd_; }
  VkFence fence() const { return fence_.get(); }
  VkSemaphore image_available() const { return image_available_.get(); }
  GpuTimer& timer() { return *timer_; }
  const Buffer& stats_copy() const { return stats_copy_; }

  // Waits for the slot's previous frame; returns it measured (GPU phases
  // from the timestamps, rays from the counters) if there was one.
  bool finish(FrameRecord& out);
  // Starts recording a new frame whose record so far is `record`.
  void begin(const FrameRecord& record);
  FrameRecord& record() { return record_; }

 private:
  Context& context_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;  // freed with the viewer's pool
  UniqueHandle<VkFence> fence_;             // destroyed after the viewer waited for the device
  UniqueHandle<VkSemaphore> image_available_;
  std::unique_ptr<GpuTimer> timer_;
  Buffer stats_copy_;
  FrameRecord record_;
  bool pending_ = false;
};

}  // namespace vkrt::view
