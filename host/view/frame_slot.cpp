#include "view/frame_slot.hpp"

#include <cstring>

#include "vk/vk_check.hpp"

namespace vkrt::view {

FrameSlot::FrameSlot(Context& context, VkCommandPool pool, uint32_t index) : context_(context) {
  VkDevice device = context.device();
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &cmd_));
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  fence_info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkFence fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device, &fence_info, nullptr, &fence));
  fence_ = UniqueHandle<VkFence>(fence, [device](VkFence f) { vkDestroyFence(device, f, nullptr); });
  VkSemaphoreCreateInfo sem_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore sem = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSemaphore(device, &sem_info, nullptr, &sem));
  image_available_ = UniqueHandle<VkSemaphore>(sem, [device](VkSemaphore s) { vkDestroySemaphore(device, s, nullptr); });
  timer_ = std::make_unique<GpuTimer>(context, 4);
  stats_copy_ = Buffer(context, sizeof(gpu::RenderStats), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::HostVisible);
  std::string name = "frame " + std::to_string(index);
  context.name_object(uint64_t(cmd_), VK_OBJECT_TYPE_COMMAND_BUFFER, name + " commands");
  context.name_object(uint64_t(fence), VK_OBJECT_TYPE_FENCE, name + " fence");
  context.name_object(uint64_t(sem), VK_OBJECT_TYPE_SEMAPHORE, name + " image available");
  context.name_object(uint64_t(stats_copy_.get()), VK_OBJECT_TYPE_BUFFER, name + " stats copy");
}

bool FrameSlot::finish(FrameRecord& out) {
  VkFence fence = fence_.get();
  VkResult waited = vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, uint64_t(600) * 1000000000ull);
  if (waited == VK_TIMEOUT) throw Error("a frame did not finish on the GPU within 600 s");
  VK_CHECK(waited);
  if (!pending_) return false;
  pending_ = false;
  for (const auto& [name, ms] : timer_->pass_ms()) {
    if (name == "render") record_.render_ms = ms;
    else if (name == "display") record_.display_ms = ms;
    else if (name == "copy") record_.copy_ms = ms;
    else if (name == "overlay") record_.overlay_ms = ms;
  }
  if (record_.pixel_samples > 0) {
    gpu::RenderStats stats{};
    std::memcpy(&stats, stats_copy_.mapped(), sizeof stats);
    auto u64 = [](uint32_t lo, uint32_t hi) { return uint64_t(hi) << 32 | lo; };
    record_.rays = u64(stats.primary_lo, stats.primary_hi) + u64(stats.shadow_lo, stats.shadow_hi) +
                   u64(stats.ao_lo, stats.ao_hi) + u64(stats.bounce_lo, stats.bounce_hi);
    record_.max_count = stats.max_count;
  }
  out = record_;
  return true;
}

void FrameSlot::begin(const FrameRecord& record) {
  VkFence fence = fence_.get();
  VK_CHECK(vkResetFences(context_.device(), 1, &fence));
  VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
  record_ = record;
  pending_ = true;
}

}  // namespace vkrt::view
