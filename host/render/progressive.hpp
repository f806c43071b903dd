// The viewer's accumulation order (progressive refinement): sample by
// sample over the whole image — every pixel gets sample k before any pixel
// gets sample k + 1 — in dispatches of at most the ray budget. Each pixel
// still receives its samples in index order, each added to its sums in
// turn, so after spp samples the sums equal the headless render's
// (RenderPass::render goes tile by tile instead) bit for bit.
//
// Worked example: 10 pixels, target 4 spp. next(25) gives 2 samples of all
// 10 pixels in one dispatch (pixels 0-9, samples 0-1: 20 pixel-samples) and
// then sample 2 of pixels 0-4 (5); next(25) then gives sample 2 of pixels
// 5-9 (5), sample 3 of all pixels (10), and stops at the target: 15.
#pragma once
#include <cstdint>
#include <vector>

#include "render_push.h"

namespace vkrt {

class ProgressiveSchedule {
 public:
  // Starts over: `pixels` pixels, `target_spp` samples each, at most
  // `paths_in_flight` rays per dispatch with `rays_per_sample` rays a
  // sample (as plan_render counts them).
  void reset(uint32_t pixels, uint32_t target_spp, uint64_t rays_per_sample, uint64_t paths_in_flight);

  // The dispatches of the next `pixel_samples` pixel-samples (at least one
  // pixel-sample unless done()): whole sample passes over every pixel
  // while the budget allows (at most MAX_SAMPLES_PER_PASS per dispatch),
  // then part of the next pass, continued by the following call.
  std::vector<gpu::RenderTile> next(uint64_t pixel_samples);

  uint32_t completed_spp() const { return sample_; }  // samples that every pixel has
  uint32_t target_spp() const { return target_; }
  uint32_t pixels() const { return pixels_; }
  bool done() const { return sample_ >= target_; }
  uint64_t pixel_samples_done() const { return uint64_t(sample_) * pixels_ + pixel_; }

 private:
  void emit(std::vector<gpu::RenderTile>& out, uint32_t first, uint32_t count, uint32_t samples) const;
  uint32_t pixels_ = 0;
  uint32_t target_ = 0;
  uint64_t rays_per_sample_ = 1;
  uint64_t ray_budget_ = 1;
  uint32_t sample_ = 0;  // the sample index of the pass in progress
  uint32_t pixel_ = 0;   // its first pixel not yet given that sample
};

}  // namespace vkrt
