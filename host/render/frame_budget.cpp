#include "render/frame_budget.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "util/summary.hpp"

namespace vkrt {

namespace {
constexpr size_t FRAMES_KEPT = 5;

void keep(std::deque<double>& values, double v) {
  values.push_back(v);
  if (values.size() > FRAMES_KEPT) values.pop_front();
}

double median(const std::deque<double>& values) {
  return summarize(std::vector<double>(values.begin(), values.end())).median;
}
constexpr uint64_t UNMEASURED_PIXEL_SAMPLES = 1u << 14;
constexpr float UNMEASURED_PREVIEW_SCALE = 0.25f;
constexpr float PREVIEW_STEP = 1.0f / 8.0f;
}  // namespace

FrameBudget::FrameBudget(double target_ms) : target_ms_(target_ms > 0 ? target_ms : 33.0) {}

void FrameBudget::record(uint64_t pixel_samples, double render_ms, double other_ms) {
  if (pixel_samples > 0 && render_ms > 0 && std::isfinite(render_ms)) {
    keep(costs_, render_ms / double(pixel_samples));
    last_pixel_samples_ = pixel_samples;
  }
  if (other_ms >= 0 && std::isfinite(other_ms)) keep(others_, other_ms);
}

double FrameBudget::cost_ms_per_pixel_sample() const { return median(costs_); }
double FrameBudget::other_ms() const { return median(others_); }

// At least a quarter of the target goes to rendering, however slow the rest.
double FrameBudget::render_budget_ms() const { return std::max(target_ms_ - other_ms(), 0.25 * target_ms_); }

uint64_t FrameBudget::still_pixel_samples() const {
  double cost = cost_ms_per_pixel_sample();
  if (cost == 0.0) return UNMEASURED_PIXEL_SAMPLES;
  const uint64_t fits = std::max<uint64_t>(1, uint64_t(render_budget_ms() / cost));
  return std::min(fits, std::max<uint64_t>(2 * last_pixel_samples_, UNMEASURED_PIXEL_SAMPLES));
}

float FrameBudget::preview_scale(uint64_t pixels) const {
  double cost = cost_ms_per_pixel_sample();
  if (cost == 0.0 || pixels == 0) return UNMEASURED_PREVIEW_SCALE;
  double s = std::sqrt(render_budget_ms() / (cost * double(pixels)));
  float stepped = std::floor(float(s) / PREVIEW_STEP) * PREVIEW_STEP;
  return std::clamp(stepped, PREVIEW_STEP, 1.0f);
}

}  // namespace vkrt
