#include "gpu/radix_sort.hpp"

#include <string>

#include "check.hpp"
#include "radix_hist32.spv.h"
#include "radix_hist64.spv.h"
#include "radix_scan.spv.h"
#include "radix_scatter32.spv.h"
#include "radix_scatter64.spv.h"

namespace vkrt {

// ---- Layout and constant checks (radix_sort.h)
static_assert(sizeof(gpu::RadixPush) == 16);
static_assert(gpu::RADIX_BUCKETS == 1u << gpu::RADIX_DIGIT_BITS);
static_assert(gpu::RADIX_MAX_PASSES * gpu::RADIX_DIGIT_BITS == 64);
static_assert(gpu::RADIX_TOTALS_OFFSET >= gpu::RADIX_DIFF_BITS_OFFSET + 2);
static_assert(gpu::RADIX_HIST_OFFSET >= gpu::RADIX_TOTALS_OFFSET + gpu::RADIX_BUCKETS);
static_assert(gpu::RADIX_TILE < 65536, "column offsets are 16-bit");
static_assert(gpu::RADIX_TILE % gpu::RADIX_MAX_WG == 0 && gpu::RADIX_BUCKETS % gpu::RADIX_MAX_WG == 0);
static_assert(gpu::RADIX_BUCKETS * gpu::RADIX_MAX_WG * 4 + 256 <= 32768,
              "per-invocation digit counters must fit the 32 KiB minimum of shared memory");
static_assert(RadixSort::MAX_TIMER_MARKS == 3 * gpu::RADIX_MAX_PASSES + 1);

namespace {

uint32_t tile_count(uint32_t n) { return (n + gpu::RADIX_TILE - 1) / gpu::RADIX_TILE; }

uint32_t pick_workgroup_size(const Context& context, uint32_t requested) {
  uint32_t wg = requested ? requested : context.info().type == "cpu" ? 8u : 16u;
  CHECK_MSG(wg == 8 || wg == 16, "RadixSort: workgroup size must be 8 or 16, not " + std::to_string(wg));
  return wg;
}

void copy_buffer(VkCommandBuffer cmd, const Buffer& src, const Buffer& dst, VkDeviceSize bytes) {
  VkBufferCopy region{0, 0, bytes};
  vkCmdCopyBuffer(cmd, src.get(), dst.get(), 1, &region);
}

}  // namespace

RadixSort::RadixSort(Context& context, uint32_t workgroup_size)
    : context_(context),
      workgroup_size_(pick_workgroup_size(context, workgroup_size)),
      hist32_(context, radix_hist32_spv, 2, sizeof(gpu::RadixPush), {{{gpu::RADIX_SPEC_WG, workgroup_size_}}}),
      hist64_(context, radix_hist64_spv, 2, sizeof(gpu::RadixPush), {{{gpu::RADIX_SPEC_WG, workgroup_size_}}}),
      scan_(context, radix_scan_spv, 1, sizeof(gpu::RadixPush)),
      scatter32_(context, radix_scatter32_spv, 5, sizeof(gpu::RadixPush), {{{gpu::RADIX_SPEC_WG, workgroup_size_}}}),
      scatter64_(context, radix_scatter64_spv, 5, sizeof(gpu::RadixPush), {{{gpu::RADIX_SPEC_WG, workgroup_size_}}}) {}

uint32_t RadixSort::pass_count(uint32_t key_bits) {
  return (key_bits + gpu::RADIX_DIGIT_BITS - 1) / gpu::RADIX_DIGIT_BITS;
}

uint64_t RadixSort::scratch_bytes(uint32_t n) const {
  uint64_t per_tile = gpu::RADIX_BUCKETS + gpu::RADIX_BUCKETS * workgroup_size_ / 2;  // hist + columns
  return 4 * (gpu::RADIX_HIST_OFFSET + per_tile * tile_count(n));
}

RadixSortScratch RadixSort::make_scratch(uint32_t n, bool keys64) const {
  RadixSortScratch s;
  s.temp_keys = Buffer(context_, uint64_t(n) * (keys64 ? 8 : 4), STORAGE_USAGE, MemoryKind::DeviceLocal);
  s.temp_values = Buffer(context_, uint64_t(n) * 4, STORAGE_USAGE, MemoryKind::DeviceLocal);
  s.scratch = Buffer(context_, scratch_bytes(n), STORAGE_USAGE, MemoryKind::DeviceLocal);
  s.capacity = n;
  s.keys64 = keys64;
  return s;
}

void RadixSort::check_sizes(const Buffer& keys, const Buffer& values, const Buffer& temp_keys,
                            const Buffer& temp_values, const Buffer& scratch, uint32_t n, uint32_t key_bits,
                            bool keys64) const {
  CHECK_MSG(key_bits <= (keys64 ? 64u : 32u),
            "RadixSort: key_bits " + std::to_string(key_bits) + " exceeds the key width");
  CHECK_MSG(n <= 0x80000000u, "RadixSort: at most 2^31 pairs");
  uint64_t key_bytes = uint64_t(n) * (keys64 ? 8 : 4);
  CHECK_MSG(keys.size() >= key_bytes && temp_keys.size() >= key_bytes, "RadixSort: key buffer too small");
  CHECK_MSG(values.size() >= uint64_t(n) * 4 && temp_values.size() >= uint64_t(n) * 4,
            "RadixSort: value buffer too small");
  CHECK_MSG(scratch.size() >= scratch_bytes(n), "RadixSort: scratch buffer too small (see make_scratch)");
}

void RadixSort::record(VkCommandBuffer cmd, const Buffer& keys, const Buffer& values, const Buffer& temp_keys,
                       const Buffer& temp_values, const Buffer& scratch, uint32_t n, uint32_t key_bits,
                       bool keys64, GpuTimer* timer) {
  check_sizes(keys, values, temp_keys, temp_values, scratch, n, key_bits, keys64);
  sets_.clear();
  if (n <= 1 || key_bits == 0) return;
  auto mark = [&](const std::string& name) {
    compute_barrier(cmd);
    if (timer) timer->mark(cmd, name);
  };
  const uint32_t passes = pass_count(key_bits);
  const uint32_t tiles = tile_count(n);
  uint32_t groups_x = 0, groups_y = 0;
  split_groups(tiles, context_.info().max_workgroup_count_x, groups_x, groups_y);
  gpu::RadixPush push{n, tiles, key_bits, 0};
  compute_barrier(cmd);  // the caller's writes of keys and values
  vkCmdFillBuffer(cmd, scratch.get(), 4 * gpu::RADIX_DIFF_BITS_OFFSET, 8, 0);  // diff bits
  compute_barrier(cmd);

  // ---- Descriptor sets: even passes read keys/values, odd passes temp
  ComputePipeline& hist = keys64 ? hist64_ : hist32_;
  ComputePipeline& scatter = keys64 ? scatter64_ : scatter32_;
  sets_.push_back(hist.bind({&keys, &scratch}));
  sets_.push_back(hist.bind({&temp_keys, &scratch}));
  sets_.push_back(scan_.bind({&scratch}));
  sets_.push_back(scatter.bind({&keys, &values, &temp_keys, &temp_values, &scratch}));
  sets_.push_back(scatter.bind({&temp_keys, &temp_values, &keys, &values, &scratch}));

  // ---- One pass per digit: upsweep, scan, downsweep (Merrill & Grimshaw 2011)
  for (uint32_t p = 0; p < passes; ++p) {
    push.pass = p;
    std::string suffix = std::to_string(p);
    hist.dispatch_groups(cmd, sets_[p & 1], &push, groups_x, groups_y);
    mark("sort.hist" + suffix);
    scan_.dispatch_groups(cmd, sets_[2], &push, gpu::RADIX_BUCKETS);
    mark("sort.scan" + suffix);
    scatter.dispatch_groups(cmd, sets_[3 + (p & 1)], &push, groups_x, groups_y);
    mark("sort.scatter" + suffix);
  }

  // ---- An odd number of passes left the result in temp: copy it back
  if (passes & 1) {
    copy_buffer(cmd, temp_keys, keys, uint64_t(n) * (keys64 ? 8 : 4));
    copy_buffer(cmd, temp_values, values, uint64_t(n) * 4);
    mark("sort.copy");
  }
}

void RadixSort::record(VkCommandBuffer cmd, const Buffer& keys, const Buffer& values,
                       const RadixSortScratch& scratch, uint32_t n, uint32_t key_bits, GpuTimer* timer) {
  CHECK_MSG(n <= scratch.capacity, "RadixSort: scratch made for fewer pairs");
  record(cmd, keys, values, scratch.temp_keys, scratch.temp_values, scratch.scratch, n, key_bits, scratch.keys64,
         timer);
}

// ---- Convenience for tests: upload, one submission, download
namespace {

template <typename Key>
void sort_pairs(Context& context, std::vector<Key>& keys, std::vector<uint32_t>& values, uint32_t key_bits) {
  CHECK_MSG(keys.size() == values.size(), "sort_on_gpu: keys and values differ in length");
  CHECK(keys.size() <= 0x80000000u);
  uint32_t n = uint32_t(keys.size());
  if (n <= 1) return;
  constexpr bool keys64 = sizeof(Key) == 8;
  RadixSort sort(context);
  RadixSortScratch scratch = sort.make_scratch(n, keys64);
  Buffer key_buffer = make_storage_buffer(context, std::span<const Key>(keys));
  Buffer value_buffer = make_storage_buffer(context, std::span<const uint32_t>(values));
  context.submit_and_wait(
      [&](VkCommandBuffer cmd) { sort.record(cmd, key_buffer, value_buffer, scratch, n, key_bits); });
  keys = download<Key>(context, key_buffer, n);
  values = download<uint32_t>(context, value_buffer, n);
}

}  // namespace

void sort_on_gpu(Context& context, std::vector<uint32_t>& keys, std::vector<uint32_t>& values, uint32_t key_bits) {
  sort_pairs(context, keys, values, key_bits);
}

void sort_on_gpu(Context& context, std::vector<uint64_t>& keys, std::vector<uint32_t>& values, uint32_t key_bits) {
  sort_pairs(context, keys, values, key_bits);
}

}  // namespace vkrt
