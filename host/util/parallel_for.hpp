// f(i) for every i in [0, n) on `threads` std::threads (at least 1), thread
// k taking i = k, k + threads, ... (interleaved, so neighbouring items of
// uneven cost spread over the threads). f must be safe to call concurrently.
#pragma once
#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace vkrt {

template <typename F>
void parallel_for_interleaved(size_t n, unsigned threads, const F& f) {
  threads = std::max(1u, threads);
  auto run = [&](unsigned k) {
    for (size_t i = k; i < n; i += threads) f(i);
  };
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(run, k);
  run(0);
  for (std::thread& t : pool) t.join();
}

}  // namespace vkrt
