// `vkrt bench-sort`: the GPU radix sort against std::stable_sort of the same
// pairs, medians over repetitions. GPU time is timestamp time per pass.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <utility>

#include "gpu/radix_sort.hpp"
#include "util/summary.hpp"

namespace vkrt {
namespace {

double median(std::vector<double> v) { return summarize(std::move(v)).median; }

template <typename Key>
std::vector<Key> random_keys(uint32_t n, uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Key> keys(n);
  for (auto& k : keys) k = Key(rng());
  return keys;
}

// ---- Host reference: std::stable_sort of (key, value) pairs by key
template <typename Key>
double host_sort_ms(const std::vector<Key>& keys, int reps, std::vector<std::pair<Key, uint32_t>>& sorted) {
  std::vector<std::pair<Key, uint32_t>> input(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) input[i] = {keys[i], uint32_t(i)};
  std::vector<double> ms;
  for (int r = 0; r < reps; ++r) {
    sorted = input;
    auto start = std::chrono::steady_clock::now();
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return median(ms);
}

// ---- GPU: fresh input copied in before each timed sort, one submission each
using Medians = std::vector<std::pair<std::string, double>>;  // in pass order, then "total"

Medians medians_in_order(const std::vector<std::string>& names, std::map<std::string, std::vector<double>>& samples) {
  Medians out;
  for (const auto& name : names) out.emplace_back(name, median(samples[name]));
  return out;
}

template <typename Key>
Medians gpu_sort_ms(Context& context, const std::vector<Key>& keys, int reps, std::vector<Key>& out_keys,
                    std::vector<uint32_t>& out_values) {
  constexpr bool keys64 = sizeof(Key) == 8;
  uint32_t n = uint32_t(keys.size());
  std::vector<uint32_t> values(n);
  for (uint32_t i = 0; i < n; ++i) values[i] = i;
  Buffer pristine_keys = make_storage_buffer(context, std::span<const Key>(keys));
  Buffer pristine_values = make_storage_buffer(context, std::span<const uint32_t>(values));
  Buffer key_buffer(context, pristine_keys.size(), STORAGE_USAGE, MemoryKind::DeviceLocal);
  Buffer value_buffer(context, pristine_values.size(), STORAGE_USAGE, MemoryKind::DeviceLocal);
  RadixSort sort(context);
  RadixSortScratch scratch = sort.make_scratch(n, keys64);
  GpuTimer timer(context, RadixSort::MAX_TIMER_MARKS);
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> samples;
  for (int r = -1; r < reps; ++r) {  // r = -1: warm-up (a driver may compile on first use)
    context.submit_and_wait([&](VkCommandBuffer cmd) {
      VkBufferCopy k{0, 0, pristine_keys.size()}, v{0, 0, pristine_values.size()};
      vkCmdCopyBuffer(cmd, pristine_keys.get(), key_buffer.get(), 1, &k);
      vkCmdCopyBuffer(cmd, pristine_values.get(), value_buffer.get(), 1, &v);
      compute_barrier(cmd);
      timer.reset(cmd);
      sort.record(cmd, key_buffer, value_buffer, scratch, n, keys64 ? 64 : 32, &timer);
    });
    if (r < 0) continue;
    for (const auto& [name, ms] : timer.pass_ms()) {
      if (r == 0) names.push_back(name);
      samples[name].push_back(ms);
    }
    samples["total"].push_back(timer.total_ms());
  }
  out_keys = download<Key>(context, key_buffer, n);
  out_values = download<uint32_t>(context, value_buffer, n);
  names.push_back("total");
  return medians_in_order(names, samples);
}

template <typename Key>
SortBenchmark benchmark(Context& context, uint32_t n, int reps) {
  std::vector<Key> keys = random_keys<Key>(n, 12345);
  std::vector<Key> gpu_keys;
  std::vector<uint32_t> gpu_values;
  SortBenchmark out;
  out.pairs = n;
  out.key_bits = int(sizeof(Key) * 8);
  out.reps = reps;
  out.gpu_ms = gpu_sort_ms(context, keys, reps, gpu_keys, gpu_values);
  std::vector<std::pair<Key, uint32_t>> sorted;
  out.host_ms = host_sort_ms(keys, reps, sorted);
  out.matches = true;
  for (uint32_t i = 0; i < n && out.matches; ++i)
    out.matches = gpu_keys[i] == sorted[i].first && gpu_values[i] == sorted[i].second;
  return out;
}

}  // namespace

std::vector<SortBenchmark> benchmark_sort(Context& context, uint32_t n, int reps) {
  reps = std::max(reps, 1);
  return {benchmark<uint32_t>(context, n, reps), benchmark<uint64_t>(context, n, reps)};
}

}  // namespace vkrt
