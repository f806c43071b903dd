// A progress line on stderr for long renders: the share of the camera
// samples done (over all tiles), elapsed and remaining time, Mrays/s (rays
// estimated as samples x rays per sample). Redrawn in place on a terminal; elsewhere (logs,
// tests) one line per 10% so that output stays short.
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
  int last_decile_ = -1;
  bool drawn_ = false;
};

}  // namespace vkrt::cli
