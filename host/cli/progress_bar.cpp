#include "cli/progress_bar.hpp"

#include <cstdio>

#include <unistd.h>

namespace vkrt::cli {

ProgressBar::ProgressBar(uint32_t spp, bool enabled)
    : spp_(spp), enabled_(enabled), terminal_(isatty(fileno(stderr)) != 0) {}

std::string ProgressBar::line(const RenderProgress& p) const {
  double done = p.samples_total ? double(p.samples_done) / double(p.samples_total) : 1.0;
  constexpr int WIDTH = 30;
  int filled = int(done * WIDTH);
  std::string bar(size_t(filled), '#');
  bar.resize(WIDTH, '.');
  double elapsed = p.elapsed_ms / 1e3;
  double remaining = done > 0 ? elapsed * (1.0 - done) / done : 0.0;
  double mrays = p.gpu_ms > 0 ? double(p.rays_done) / (p.gpu_ms * 1e3) : 0.0;
  char text[200];
  std::snprintf(text, sizeof text, "[%s] %5.1f%% of %.2fM samples (%u spp)  %.1f s elapsed, %.1f s left, %.2f Mrays/s",
                bar.c_str(), 100.0 * done, double(p.samples_total) / 1e6, spp_, elapsed, remaining, mrays);
  return text;
}

void ProgressBar::update(const RenderProgress& p) {
  if (!enabled_) return;
  if (terminal_) {
    std::fprintf(stderr, "\r%s", line(p).c_str());
    drawn_ = true;
  } else {
    int decile = p.samples_total ? int(10 * p.samples_done / p.samples_total) : 10;
    if (decile != last_decile_) std::fprintf(stderr, "vkrt: %s\n", line(p).c_str());
    last_decile_ = decile;
  }
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && terminal_ && drawn_) std::fprintf(stderr, "\n");
}

}  // namespace vkrt::cli
