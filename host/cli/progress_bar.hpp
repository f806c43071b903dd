// A progress line on stderr for long renders: the share of the camera
// samples done (over all tiles), elapsed and remaining time, Mrays/s (the
// rays the shaders counted over the GPU time). Redrawn in place on a
// terminal; elsewhere (logs, pipes, tests) a line whenever another 5% is
// done or 10 s have passed since the last line. The time left is the
// measured rate since the first update (the first pass, which pays for
// warm-up, is left out) times the samples left.
#pragma once
#include <cstdint>
#include <string>

#include "gpu/render_pass.hpp"

namespace vkrt::cli {

class ProgressBar {
 public:
  ProgressBar(uint32_t spp, bool enabled);
  void update(const RenderProgress& progress);
  void finish();

 private:
  std::string line(const RenderProgress& p) const;
  uint32_t spp_;
  bool enabled_;
  bool terminal_;
  int last_step_ = -1;         // the last line's 5% step (not on a terminal)
  double last_line_ms_ = 0;    // and its elapsed time
  double first_ms_ = -1;       // the first update's elapsed time and share done
  double first_done_ = 0;
  bool drawn_ = false;
};

}  // namespace vkrt::cli
