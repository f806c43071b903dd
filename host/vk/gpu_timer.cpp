#include "vk/gpu_timer.hpp"

#include "vk/vk_check.hpp"

namespace vkrt {

GpuTimer::GpuTimer(Context& context, uint32_t max_marks) : context_(context), max_marks_(max_marks + 1) {
  if (context.info().timestamp_valid_bits == 0) return;
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = max_marks_;
  VK_CHECK(vkCreateQueryPool(context.device(), &info, nullptr, &pool_));
}

GpuTimer::~GpuTimer() {
  if (pool_ && !device_work_abandoned()) vkDestroyQueryPool(context_.device(), pool_, nullptr);
}

void GpuTimer::reset(VkCommandBuffer cmd) {
  names_.clear();
  if (!pool_) return;
  vkCmdResetQueryPool(cmd, pool_, 0, max_marks_);
  mark(cmd, "start");
}

void GpuTimer::mark(VkCommandBuffer cmd, std::string name) {
  if (!pool_) return;
  CHECK_MSG(names_.size() < max_marks_, "GpuTimer: more marks than allocated");
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_, uint32_t(names_.size()));
  names_.push_back(std::move(name));
}

std::vector<std::pair<std::string, double>> GpuTimer::pass_ms() const {
  std::vector<std::pair<std::string, double>> out;
  if (!pool_ || names_.size() < 2) return out;
  std::vector<uint64_t> ticks(names_.size());
  VK_CHECK(vkGetQueryPoolResults(context_.device(), pool_, 0, uint32_t(ticks.size()),
                                 ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  uint32_t bits = context_.info().timestamp_valid_bits;
  uint64_t mask = bits >= 64 ? ~0ull : ((1ull << bits) - 1);
  double ns_per_tick = context_.info().timestamp_period_ns;
  for (size_t i = 1; i < ticks.size(); ++i) {
    uint64_t delta = (ticks[i] - ticks[i - 1]) & mask;
    out.emplace_back(names_[i], double(delta) * ns_per_tick * 1e-6);
  }
  return out;
}

double GpuTimer::total_ms() const {
  double total = 0;
  for (const auto& [name, ms] : pass_ms()) total += ms;
  return total;
}

}  // namespace vkrt
