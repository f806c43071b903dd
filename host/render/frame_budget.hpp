// Keeps the viewer's frame time near a target on any device. From the
// measured GPU times of finished frames it estimates what one pixel-sample
// of the render costs and what the rest of a frame costs (display pass,
// copy, overlay), and sizes the next frame's work to fit:
//   still camera:  pixel-samples = (target - other) / cost;
//   moving camera: a preview at scale s of the image at 1 spp, with
//                  s^2 * pixels * cost <= target - other, s in steps of 1/8
//                  from 1/8 to 1 (steps, so that the size does not flicker).
// Both costs are the medians of the last five measured frames: one slow
// frame (a shader compiled on first use, a page fault storm) does not
// shrink the next ones, and a real change of cost is followed within three
// frames. Until a frame has been measured (at the start, and after reset(),
// which the viewer calls when the scene, BVH or render settings change) the
// cost is unknown: a still frame then renders 2^14 pixel-samples and a
// preview uses scale 1/4 (small: a new setting may be far slower). A still
// frame renders at most twice the pixel-samples of the last measured one:
// the cost was measured on the pixels that frame rendered, and the next ones
// may cost several times more (the top rows are often sky, the model below;
// kernels compiling in the background take cores), so the frame grows
// towards the budget in steps rather than jumping past it.
#pragma once
#include <cstdint>
#include <deque>

namespace vkrt {

class FrameBudget {
 public:
  explicit FrameBudget(double target_ms);

  // One finished frame: it rendered `pixel_samples` in `render_ms` (GPU) and
  // spent `other_ms` on everything else.
  void record(uint64_t pixel_samples, double render_ms, double other_ms);
  // Forgets the measured cost (not the rest of the frame's).
  void reset() {
    costs_.clear();
    last_pixel_samples_ = 0;
  }

  uint64_t still_pixel_samples() const;
  // The preview scale for an image of `pixels` pixels (see above).
  float preview_scale(uint64_t pixels) const;

  double target_ms() const { return target_ms_; }
  double cost_ms_per_pixel_sample() const;  // 0 until measured
  double other_ms() const;

 private:
  double render_budget_ms() const;
  double target_ms_;
  std::deque<double> costs_, others_;  // the last five frames'
  uint64_t last_pixel_samples_ = 0;    // of the last measured frame
};

}  // namespace vkrt
