#include "cli/interrupt.hpp"

#include <csignal>
#include <ctime>
#include <unistd.h>

namespace vkrt::cli {
namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};
std::atomic<long long> g_first_ns{0};  // CLOCK_MONOTONIC of the first signal
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free &&
                  std::atomic<long long>::is_always_lock_free,
              "signal handlers may only touch lock-free atomics");

long long monotonic_ns() {  // clock_gettime is async-signal-safe
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (long long)t.tv_sec * 1000000000LL + t.tv_nsec;
}

extern "C" void on_signal(int signal) {
  if (!g_interrupted.load()) {
    g_first_ns.store(monotonic_ns());
    g_signal.store(signal);
    g_interrupted.store(true);
    return;
  }
  // A second signal a second or more after the first: the user insists.
  // Sooner, it is the same request sent twice (to the process and to its
  // group, as coreutils timeout and service managers do): ignored.
  if (monotonic_ns() - g_first_ns.load() >= 1000000000LL) _exit(128 + signal);
}

struct sigaction g_previous_int, g_previous_term;

}  // namespace

InterruptGuard::InterruptGuard() {
  g_interrupted.store(false);
  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

const std::atomic<bool>& InterruptGuard::flag() const { return g_interrupted; }

int InterruptGuard::signal() const { return g_signal.load(); }

const char* InterruptGuard::signal_name() const {
  switch (g_signal.load()) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "no signal";
  }
}

}  // namespace vkrt::cli
