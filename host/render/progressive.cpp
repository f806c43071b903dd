#include "render/progressive.hpp"

#include <algorithm>

#include "check.hpp"
#include "gpu/render_pass.hpp"

namespace vkrt {

void ProgressiveSchedule::reset(uint32_t pixels, uint32_t target_spp, uint64_t rays_per_sample,
                                uint64_t paths_in_flight) {
  CHECK(rays_per_sample > 0);
  pixels_ = pixels;
  target_ = pixels == 0 ? 0 : target_spp;
  rays_per_sample_ = rays_per_sample;
  ray_budget_ = std::max<uint64_t>(paths_in_flight, 1);
  sample_ = 0;
  pixel_ = 0;
}

// Pixels [first, first + count) get `samples` samples from sample_, in
// dispatches of at most the ray budget (and MAX_TILE_PIXELS pixels).
void ProgressiveSchedule::emit(std::vector<gpu::RenderTile>& out, uint32_t first, uint32_t count,
                               uint32_t samples) const {
  uint64_t per_dispatch = std::clamp<uint64_t>(ray_budget_ / (rays_per_sample_ * samples), 1, MAX_TILE_PIXELS);
  for (uint64_t p = first; p < uint64_t(first) + count; p += per_dispatch) {
    uint32_t n = uint32_t(std::min<uint64_t>(per_dispatch, uint64_t(first) + count - p));
    out.push_back({uint32_t(p), n, sample_, samples});
  }
}

std::vector<gpu::RenderTile> ProgressiveSchedule::next(uint64_t pixel_samples) {
  std::vector<gpu::RenderTile> out;
  uint64_t budget = std::max<uint64_t>(pixel_samples, 1);
  while (budget > 0 && !done()) {
    if (pixel_ == 0 && budget >= pixels_) {
      // Whole passes: n samples of every pixel. A dispatch of n samples
      // must stay within the ray budget with at least one pixel.
      uint64_t n = std::min<uint64_t>({budget / pixels_, target_ - sample_, MAX_SAMPLES_PER_PASS,
                                       std::max<uint64_t>(ray_budget_ / rays_per_sample_, 1)});
      emit(out, 0, pixels_, uint32_t(n));
      sample_ += uint32_t(n);
      budget -= n * pixels_;
    } else {
      uint32_t count = uint32_t(std::min<uint64_t>(budget, pixels_ - pixel_));
      emit(out, pixel_, count, 1);
      pixel_ += count;
      budget -= count;
      if (pixel_ == pixels_) {
        pixel_ = 0;
        sample_++;
      }
    }
  }
  return out;
}

}  // namespace vkrt
