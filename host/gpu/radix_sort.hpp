// GPU LSD radix sort of (key, value) pairs for the LBVH builder: stable,
// 32-bit keys (uint[]) or 64-bit keys (uvec2 {lo, hi}, i.e. a uint64_t
// array's bytes), 32-bit values. 8-bit digits, only the passes that cover
// key_bits. Reduce-then-scan (Merrill & Grimshaw 2011), per pass:
//   radix_hist    per-tile digit histogram (digit-major) and per-invocation
//                 column offsets; pass 0 also ORs key ^ key[0] together
//   radix_scan    exclusive scan over tiles, per digit
//   radix_scatter stable scatter to the scanned offsets
// then one sequential unpack. Pass 0 reads the caller's keys and values,
// later passes ping-pong interleaved pairs between temp0 and temp1, and the
// unpack writes the result back into the caller's keys and values.
// Per-tile histograms are per pass: each pass's tiles are the previous
// pass's output, so one upfront pass could only give global digit totals.
// A pass whose digit is constant over all keys (its diff bits are 0) is seen
// on the GPU, without readback: its hist and scan return at once and its
// scatter is a plain copy, so the result's location is static.
// No decoupled look-back and no subgroup operations: correct on any
// subgroup size and without forward progress between workgroups.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "radix_sort.h"
#include "vk/buffer.hpp"
#include "vk/compute_pipeline.hpp"
#include "vk/gpu_timer.hpp"

namespace vkrt {

struct RadixSortOptions {
  uint32_t workgroup_size = 0;  // invocations per tile, 8 or 16; 0: 8 on CPU devices, else 16
  bool use_int64 = true;        // 64-bit elements as uint64_t where the device has shaderInt64
};

// Temporary buffers for sorting up to `capacity` pairs (see record()).
struct RadixSortScratch {
  Buffer temp0;    // pairs {key, value}: n * 8 bytes (32-bit keys) or n * 16 (64-bit keys)
  Buffer temp1;    // the same again (ping-pong)
  Buffer scratch;  // diff bits, totals, histograms, columns: see radix_sort.h
  uint32_t capacity = 0;
  bool keys64 = false;
};

class RadixSort {
 public:
  // Timer marks record() writes at most: hist, scan, scatter per pass, unpack.
  static constexpr uint32_t MAX_TIMER_MARKS = 3 * 8 + 1;

  explicit RadixSort(Context& context, const RadixSortOptions& options = {});
  ~RadixSort();

  // Digit passes for key_bits (1..64): ceil(key_bits / 8).
  static uint32_t pass_count(uint32_t key_bits);
  // The pipelines a sort of 32- or 64-bit keys dispatches (warm-ups).
  std::vector<const ComputePipeline*> pipelines(bool keys64) const;
  // Bytes of one pair {key, value} in temp0/temp1.
  static uint32_t pair_bytes(bool keys64) { return keys64 ? 16 : 8; }
  Context& context() const { return context_; }
  uint32_t workgroup_size() const { return workgroup_size_; }
  bool uses_int64() const { return int64_; }
  uint64_t scratch_bytes(uint32_t n) const;
  RadixSortScratch make_scratch(uint32_t n, bool keys64) const;

  // Records the sort of keys[0, n) with values[0, n) into `cmd`, one
  // dispatch per step with barriers between (the first command is a barrier,
  // and so is the last). Sorts by the low key_bits bits (higher bits are
  // ignored, so pass keys < 2^key_bits); key_bits <= 32, or <= 64 with keys64.
  // The result is always in `keys` and `values`. temp0/temp1/scratch as
  // make_scratch() sizes them. n <= 1 or key_bits == 0 records nothing.
  // With a timer (reset by the caller) marks "sort.hist<i>", "sort.scan<i>",
  // "sort.scatter<i>" per pass i and "sort.unpack". The descriptor sets
  // live until the next record(): submit and wait before calling it again.
  void record(VkCommandBuffer cmd, const Buffer& keys, const Buffer& values, const Buffer& temp0,
              const Buffer& temp1, const Buffer& scratch, uint32_t n, uint32_t key_bits, bool keys64,
              GpuTimer* timer = nullptr);
  void record(VkCommandBuffer cmd, const Buffer& keys, const Buffer& values, const RadixSortScratch& scratch,
              uint32_t n, uint32_t key_bits, GpuTimer* timer = nullptr);

 private:
  struct Layout;  // where one pass reads and writes
  void check_sizes(const Buffer& keys, const Buffer& values, const Buffer& temp0, const Buffer& temp1,
                   const Buffer& scratch, uint32_t n, uint32_t key_bits, bool keys64) const;
  void record_pass(VkCommandBuffer cmd, const Layout& layout, const Buffer& scratch, gpu::RadixPush push,
                   GpuTimer* timer);

  Context& context_;
  uint32_t workgroup_size_;
  bool int64_;
  std::unique_ptr<ComputePipeline> hist_, scan_;
  // radix_scatter variants, [0]: 32-bit keys, [1]: 64-bit keys
  std::unique_ptr<ComputePipeline> to_pairs_[2], pairs_[2], from_pairs_[2];
  std::vector<DescriptorSet> sets_;  // kept alive until the next record()
};

// Uploads, sorts on the GPU (one submission) and downloads, in place. The
// Context overloads build a RadixSort per call (its pipelines compile on
// first use: ~1 s each on lavapipe with a cold shader cache).
void sort_on_gpu(RadixSort& sort, std::vector<uint32_t>& keys, std::vector<uint32_t>& values,
                 uint32_t key_bits = 32);
void sort_on_gpu(RadixSort& sort, std::vector<uint64_t>& keys, std::vector<uint32_t>& values,
                 uint32_t key_bits = 64);
void sort_on_gpu(Context& context, std::vector<uint32_t>& keys, std::vector<uint32_t>& values,
                 uint32_t key_bits = 32);
void sort_on_gpu(Context& context, std::vector<uint64_t>& keys, std::vector<uint32_t>& values,
                 uint32_t key_bits = 64);

// The sort of n random (key, value) pairs on the GPU and by std::stable_sort
// on the host, side by side (`vkrt bench-sort` prints it).
struct SortBenchmark {
  uint32_t pairs = 0;
  int key_bits = 32;
  int reps = 0;
  std::vector<std::pair<std::string, double>> gpu_ms;  // median per pass (timestamps), then "total"
  double host_ms = 0;  // median of std::stable_sort
  bool matches = false;  // the GPU result equals std::stable_sort's
};

// For 32-bit and then 64-bit keys: `reps` timed sorts after a warm-up.
std::vector<SortBenchmark> benchmark_sort(Context& context, uint32_t n, int reps);

}  // namespace vkrt
