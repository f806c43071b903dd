// GPU LSD radix sort of (key, value) pairs for the LBVH builder: stable,
// 32-bit keys (uint[]) or 64-bit keys (uvec2 {lo, hi}, i.e. a uint64_t
// array's bytes), 32-bit values. 8-bit digits, only the passes that cover
// key_bits. Reduce-then-scan (Merrill & Grimshaw 2011), per pass:
//   radix_hist    per-tile digit histogram (digit-major) + per-invocation
//                 column offsets; pass 0 also ORs key ^ key[0] together
//   radix_scan    exclusive scan over tiles, per digit
//   radix_scatter stable scatter, ping-pong keys <-> temp
// A pass whose digit is constant over all keys (its diff bits are 0) is
// seen on the GPU: its hist and scan do nothing and its scatter is a copy.
// No decoupled look-back and no subgroup operations: correct on any
// subgroup size and without forward progress between workgroups.
#pragma once
#include <cstdint>
#include <vector>

#include "radix_sort.h"
#include "vk/buffer.hpp"
#include "vk/compute_pipeline.hpp"
#include "vk/gpu_timer.hpp"

namespace vkrt {

// Temporary buffers for sorting up to `capacity` pairs.
struct RadixSortScratch {
  Buffer temp_keys;
  Buffer temp_values;
  Buffer scratch;  // diff bits, totals, histograms, columns: see radix_sort.h
  uint32_t capacity = 0;
  bool keys64 = false;
};

class RadixSort {
 public:
  // Timer marks record() writes at most: hist, scan, scatter per pass, copy.
  static constexpr uint32_t MAX_TIMER_MARKS = 3 * 8 + 1;

  // workgroup_size: invocations per tile (8 or 16); 0 picks 8 on CPU
  // devices (lavapipe: fewer columns to scan), 16 elsewhere.
  explicit RadixSort(Context& context, uint32_t workgroup_size = 0);

  // Digit passes for key_bits (1..64): ceil(key_bits / 8).
  static uint32_t pass_count(uint32_t key_bits);
  uint32_t workgroup_size() const { return workgroup_size_; }
  uint64_t scratch_bytes(uint32_t n) const;
  RadixSortScratch make_scratch(uint32_t n, bool keys64) const;

  // Records the sort of keys[0, n) with values[0, n) into `cmd`, one
  // dispatch per step with barriers between (the first command is a barrier,
  // and so is the last). Sorts by the low key_bits bits (higher bits are
  // ignored, so pass keys < 2^key_bits); key_bits <= 32, or <= 64 with keys64.
  // The result is in `keys` and `values` (an odd number of passes ends with a
  // copy back from temp). n <= 1 or key_bits == 0 records nothing. With a
  // timer (reset by the caller) marks "sort.hist<i>", "sort.scan<i>",
  // "sort.scatter<i>" per pass i and "sort.copy". The descriptor sets live
  // until the next record(): submit and wait before calling it again.
  void record(VkCommandBuffer cmd, const Buffer& keys, const Buffer& values, const Buffer& temp_keys,
              const Buffer& temp_values, const Buffer& scratch, uint32_t n, uint32_t key_bits, bool keys64,
              GpuTimer* timer = nullptr);
  void record(VkCommandBuffer cmd, const Buffer& keys, const Buffer& values, const RadixSortScratch& scratch,
              uint32_t n, uint32_t key_bits, GpuTimer* timer = nullptr);

 private:
  void check_sizes(const Buffer& keys, const Buffer& values, const Buffer& temp_keys, const Buffer& temp_values,
                   const Buffer& scratch, uint32_t n, uint32_t key_bits, bool keys64) const;

  Context& context_;
  uint32_t workgroup_size_;
  ComputePipeline hist32_, hist64_, scan_, scatter32_, scatter64_;
  std::vector<DescriptorSet> sets_;  // kept alive until the next record()
};

// Uploads, sorts on the GPU (one submission) and downloads, in place.
void sort_on_gpu(Context& context, std::vector<uint32_t>& keys, std::vector<uint32_t>& values,
                 uint32_t key_bits = 32);
void sort_on_gpu(Context& context, std::vector<uint64_t>& keys, std::vector<uint32_t>& values,
                 uint32_t key_bits = 64);

// Prints median GPU ms per pass and in total (timestamps) for sorting n
// random (32-bit key, value) and (64-bit key, value) pairs, the median ms of
// std::stable_sort of the same pairs on the host, and the ratio.
void print_sort_benchmark(Context& context, uint32_t n, int reps);

}  // namespace vkrt
