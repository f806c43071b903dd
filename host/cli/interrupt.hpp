// SIGINT and SIGTERM during a long command (vkrt render): the first one
// sets a flag that the render loop checks after each dispatch, so the
// image accumulated so far is written and the command exits 128 + the
// signal (130, 143). A second signal a second or more later ends the
// process at once (exit 128 + signal, nothing written); one within a second
// is the same request delivered twice (to the process and its group) and is
// ignored. Installed while an InterruptGuard lives.
#pragma once
#include <atomic>

namespace vkrt::cli {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  const std::atomic<bool>& flag() const;
  int signal() const;  // the signal received, 0 for none
  const char* signal_name() const;
};

}  // namespace vkrt::cli
