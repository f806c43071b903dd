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
  // The rate since the first update; until a second one, the whole elapsed time's.
  const bool measured = first_ms_ >= 0 && done > first_done_;
  const double rate_s = measured ? (p.elapsed_ms - first_ms_) / 1e3 / (done - first_done_)
                        : done > 0 ? elapsed / done
                                   : 0.0;
  double remaining = rate_s * (1.0 - done);
  double mrays = p.gpu_ms > 0 ? double(p.rays_done) / (p.gpu_ms * 1e3) : 0.0;
  char text[200];
  std::snprintf(text, sizeof text, "[%s] %5.1f%% of %.2fM samples (%u spp)  %.1f s elapsed, %.1f s left, %.2f Mrays/s",
                bar.c_str(), 100.0 * done, double(p.samples_total) / 1e6, spp_, elapsed, remaining, mrays);
  return text;
}

void ProgressBar::update(const RenderProgress& p) {
  if (!enabled_) return;
  const double done = p.samples_total ? double(p.samples_done) / double(p.samples_total) : 1.0;
  if (terminal_) {
    std::fprintf(stderr, "\r%s", line(p).c_str());
    drawn_ = true;
  } else {
    const int step = int(20.0 * done);
    if (step != last_step_ || p.elapsed_ms - last_line_ms_ >= 10000.0) {
      std::fprintf(stderr, "vkrt: %s\n", line(p).c_str());
      last_step_ = step;
      last_line_ms_ = p.elapsed_ms;
    }
  }
  if (first_ms_ < 0) {
    first_ms_ = p.elapsed_ms;
    first_done_ = done;
  }
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && terminal_ && drawn_) std::fprintf(stderr, "\n");
}

}  // namespace vkrt::cli
