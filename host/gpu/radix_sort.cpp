#include "gpu/radix_sort.hpp"

#include <string>

#include "check.hpp"

namespace vkrt {

// ---- Layout and constant checks (radix_sort.h)
static_assert(sizeof(gpu::RadixPush) == 32);
static_assert(gpu::RADIX_BUCKETS == 1u << gpu::RADIX_DIGIT_BITS);
static_assert(gpu::RADIX_MAX_PASSES * gpu::RADIX_DIGIT_BITS == 64 && 32 % gpu::RADIX_DIGIT_BITS == 0);
static_assert(gpu::RADIX_TOTALS_OFFSET >= gpu::RADIX_DIFF_BITS_OFFSET + 2);
static_assert(gpu::RADIX_HIST_OFFSET >= gpu::RADIX_TOTALS_OFFSET + gpu::RADIX_BUCKETS);
static_assert(gpu::RADIX_TILE <= 65536, "column offsets (keys of earlier invocations in the tile) are 16-bit");
static_assert(gpu::RADIX_TILE % gpu::RADIX_MAX_WG == 0 && gpu::RADIX_BUCKETS % gpu::RADIX_MAX_WG == 0);
static_assert(gpu::RADIX_BUCKETS * gpu::RADIX_MAX_WG * 4 + 256 <= 32768,
              "per-invocation digit counters must fit the 32 KiB minimum of shared memory");
static_assert(RadixSort::MAX_TIMER_MARKS == 3 * gpu::RADIX_MAX_PASSES + 1);
static_assert(gpu::RADIX_BUCKETS % gpu::RADIX_SCAN_WG == 0);

// Where one pass reads and writes; nullptr bindings are unused.
struct RadixSort::Layout {
  const Buffer* hist_words = nullptr;  // nullptr: no upsweep (unpack)
  uint32_t hist_flags = 0;             // RADIX_FLAG_KEY64 or 0
  uint32_t hist_stride = 1;            // uints per element of hist_words
  ComputePipeline* scatter = nullptr;
  const Buffer *src_keys = nullptr, *src_values = nullptr, *src_pairs = nullptr;
  const Buffer *dst_keys = nullptr, *dst_values = nullptr, *dst_pairs = nullptr;
};

namespace {

uint32_t tile_count(uint32_t n) { return (n + gpu::RADIX_TILE - 1) / gpu::RADIX_TILE; }

uint32_t pick_workgroup_size(const Context& context, uint32_t requested) {
  uint32_t wg = requested ? requested : context.info().type == "cpu" ? 8u : 16u;
  CHECK_MSG(wg == 8 || wg == 16, "RadixSort: workgroup size must be 8 or 16, not " + std::to_string(wg));
  return wg;
}

std::unique_ptr<ComputePipeline> pipeline(Context& context, Kernel kernel, uint32_t bindings,
                                          std::vector<SpecializationConstant> constants) {
  return std::make_unique<ComputePipeline>(context, kernel, bindings, uint32_t(sizeof(gpu::RadixPush)), constants);
}

}  // namespace

RadixSort::RadixSort(Context& context, const RadixSortOptions& options)
    : context_(context),
      workgroup_size_(pick_workgroup_size(context, options.workgroup_size)),
      int64_(options.use_int64 && context.int64_enabled()) {
  using namespace gpu;
  const uint32_t wg = workgroup_size_;
  hist_ = pipeline(context, Kernel::radix_hist, 2, {{RADIX_SPEC_WG, wg}});
  scan_ = pipeline(context, Kernel::radix_scan, 1, {});
  const Kernel scatter[2] = {int64_ ? Kernel::radix_scatter32_int64 : Kernel::radix_scatter32,
                             int64_ ? Kernel::radix_scatter64_int64 : Kernel::radix_scatter64};
  auto variant = [&](uint32_t src_pairs, uint32_t dst_pairs) {
    return std::vector<SpecializationConstant>{
        {RADIX_SPEC_WG, wg}, {RADIX_SPEC_SRC_PAIRS, src_pairs}, {RADIX_SPEC_DST_PAIRS, dst_pairs}};
  };
  for (int w = 0; w < 2; ++w) {
    to_pairs_[w] = pipeline(context, scatter[w], RADIX_SCATTER_BINDINGS, variant(0, 1));
    pairs_[w] = pipeline(context, scatter[w], RADIX_SCATTER_BINDINGS, variant(1, 1));
    from_pairs_[w] = pipeline(context, scatter[w], RADIX_SCATTER_BINDINGS, variant(1, 0));
  }
}

RadixSort::~RadixSort() = default;

std::vector<const ComputePipeline*> RadixSort::pipelines(bool keys64) const {
  const int w = keys64 ? 1 : 0;
  return {hist_.get(), scan_.get(), to_pairs_[w].get(), pairs_[w].get(), from_pairs_[w].get()};
}

uint32_t RadixSort::pass_count(uint32_t key_bits) {
  return (key_bits + gpu::RADIX_DIGIT_BITS - 1) / gpu::RADIX_DIGIT_BITS;
}

uint64_t RadixSort::scratch_bytes(uint32_t n) const {
  uint64_t per_tile = gpu::RADIX_BUCKETS + gpu::RADIX_BUCKETS * workgroup_size_ / 2;  // hist + columns
  return 4 * (gpu::RADIX_HIST_OFFSET + per_tile * tile_count(n));
}

RadixSortScratch RadixSort::make_scratch(uint32_t n, bool keys64) const {
  RadixSortScratch s;
  s.temp0 = Buffer(context_, uint64_t(n) * pair_bytes(keys64), STORAGE_USAGE, MemoryKind::DeviceLocal);
  s.temp1 = Buffer(context_, uint64_t(n) * pair_bytes(keys64), STORAGE_USAGE, MemoryKind::DeviceLocal);
  s.scratch = Buffer(context_, scratch_bytes(n), STORAGE_USAGE, MemoryKind::DeviceLocal);
  s.capacity = n;
  s.keys64 = keys64;
  return s;
}

void RadixSort::check_sizes(const Buffer& keys, const Buffer& values, const Buffer& temp0, const Buffer& temp1,
                            const Buffer& scratch, uint32_t n, uint32_t key_bits, bool keys64) const {
  CHECK_MSG(key_bits <= (keys64 ? 64u : 32u),
            "RadixSort: key_bits " + std::to_string(key_bits) + " exceeds the key width");
  CHECK_MSG(n <= 0x80000000u, "RadixSort: at most 2^31 pairs");
  CHECK_MSG(keys.size() >= uint64_t(n) * (keys64 ? 8 : 4) && values.size() >= uint64_t(n) * 4,
            "RadixSort: keys or values buffer too small");
  uint64_t pairs = uint64_t(n) * pair_bytes(keys64);
  CHECK_MSG(temp0.size() >= pairs && (pass_count(key_bits) < 2 || temp1.size() >= pairs),
            "RadixSort: temp buffers too small (see make_scratch)");
  CHECK_MSG(scratch.size() >= scratch_bytes(n), "RadixSort: scratch buffer too small (see make_scratch)");
}

// ---- One pass: upsweep, scan, downsweep, each followed by a barrier
void RadixSort::record_pass(VkCommandBuffer cmd, const Layout& l, const Buffer& scratch, gpu::RadixPush push,
                            GpuTimer* timer) {
  auto mark = [&](const char* step) {
    compute_barrier(cmd);
    if (timer) timer->mark(cmd, std::string("sort.") + step + std::to_string(push.pass));
  };
  uint32_t x = 0, y = 0;
  split_groups(push.tiles, context_.info().max_workgroup_count_x, x, y);
  if (l.hist_words) {
    gpu::RadixPush hist_push = push;
    hist_push.flags = l.hist_flags;
    hist_push.stride = l.hist_stride;
    sets_.push_back(hist_->bind({l.hist_words, &scratch}));
    hist_->dispatch_groups(cmd, sets_.back(), &hist_push, x, y);
    mark("hist");
    sets_.push_back(scan_->bind({&scratch}));
    scan_->dispatch_groups(cmd, sets_.back(), &push, gpu::RADIX_BUCKETS / gpu::RADIX_SCAN_WG);
    mark("scan");
  }
  auto or_dummy = [&](const Buffer* b) { return b ? b : &scratch; };  // bound, never read
  sets_.push_back(l.scatter->bind({or_dummy(l.src_keys), or_dummy(l.src_values), or_dummy(l.src_pairs),
                                   or_dummy(l.dst_keys), or_dummy(l.dst_values), or_dummy(l.dst_pairs),
                                   &scratch}));
  l.scatter->dispatch_groups(cmd, sets_.back(), &push, x, y);
  if (l.hist_words) mark("scatter");
}

void RadixSort::record(VkCommandBuffer cmd, const Buffer& keys, const Buffer& values, const Buffer& temp0,
                       const Buffer& temp1, const Buffer& scratch, uint32_t n, uint32_t key_bits, bool keys64,
                       GpuTimer* timer) {
  check_sizes(keys, values, temp0, temp1, scratch, n, key_bits, keys64);
  sets_.clear();
  if (n <= 1 || key_bits == 0) return;
  const uint32_t passes = pass_count(key_bits);
  compute_barrier(cmd);  // the caller's writes of keys and values
  vkCmdFillBuffer(cmd, scratch.get(), 4 * gpu::RADIX_DIFF_BITS_OFFSET, 8, 0);
  compute_barrier(cmd);
  gpu::RadixPush push{n, tile_count(n), key_bits, 0, 0, 0, 0, 0};

  // ---- keys/values -> pairs temp0 -> temp1 -> temp0 ..., then a sequential
  // unpack into keys/values (random stores into two arrays at once cost
  // lavapipe ~50% more than into one array of pairs)
  const int w = keys64 ? 1 : 0;
  const uint32_t pair_uints = pair_bytes(keys64) / 4;
  for (uint32_t p = 0; p < passes; ++p) {
    const Buffer* src = p % 2 == 1 ? &temp0 : &temp1;  // pairs written by pass p - 1
    const Buffer* dst = p % 2 == 0 ? &temp0 : &temp1;
    Layout l = {src, 0, pair_uints, pairs_[w].get(), nullptr, nullptr, src, nullptr, nullptr, dst};
    if (p == 0)
      l = {&keys, keys64 ? gpu::RADIX_FLAG_KEY64 : 0, keys64 ? 2u : 1u, to_pairs_[w].get(), &keys, &values,
           nullptr, nullptr, nullptr, dst};
    push.pass = p;
    record_pass(cmd, l, scratch, push, timer);
  }
  push.flags = gpu::RADIX_FLAG_COPY;
  const Buffer* result = passes % 2 == 1 ? &temp0 : &temp1;
  record_pass(cmd, {nullptr, 0, 0, from_pairs_[w].get(), nullptr, nullptr, result, &keys, &values, nullptr},
              scratch, push, timer);
  compute_barrier(cmd);
  if (timer) timer->mark(cmd, "sort.unpack");
}

void RadixSort::record(VkCommandBuffer cmd, const Buffer& keys, const Buffer& values,
                       const RadixSortScratch& scratch, uint32_t n, uint32_t key_bits, GpuTimer* timer) {
  CHECK_MSG(n <= scratch.capacity, "RadixSort: scratch made for fewer pairs");
  record(cmd, keys, values, scratch.temp0, scratch.temp1, scratch.scratch, n, key_bits, scratch.keys64, timer);
}

// ---- Convenience for tests: upload, one submission, download
namespace {

template <typename Key>
void sort_pairs(RadixSort& sort, std::vector<Key>& keys, std::vector<uint32_t>& values, uint32_t key_bits) {
  CHECK_MSG(keys.size() == values.size(), "sort_on_gpu: keys and values differ in length");
  CHECK(keys.size() <= 0x80000000u);
  uint32_t n = uint32_t(keys.size());
  if (n <= 1) return;
  constexpr bool keys64 = sizeof(Key) == 8;
  Context& context = sort.context();
  RadixSortScratch scratch = sort.make_scratch(n, keys64);
  Buffer key_buffer = make_storage_buffer(context, std::span<const Key>(keys));
  Buffer value_buffer = make_storage_buffer(context, std::span<const uint32_t>(values));
  context.submit_and_wait(
      [&](VkCommandBuffer cmd) { sort.record(cmd, key_buffer, value_buffer, scratch, n, key_bits); });
  keys = download<Key>(context, key_buffer, n);
  values = download<uint32_t>(context, value_buffer, n);
}

}  // namespace

void sort_on_gpu(RadixSort& sort, std::vector<uint32_t>& keys, std::vector<uint32_t>& values, uint32_t key_bits) {
  sort_pairs(sort, keys, values, key_bits);
}

void sort_on_gpu(RadixSort& sort, std::vector<uint64_t>& keys, std::vector<uint32_t>& values, uint32_t key_bits) {
  sort_pairs(sort, keys, values, key_bits);
}

void sort_on_gpu(Context& context, std::vector<uint32_t>& keys, std::vector<uint32_t>& values, uint32_t key_bits) {
  RadixSort sort(context);
  sort_pairs(sort, keys, values, key_bits);
}

void sort_on_gpu(Context& context, std::vector<uint64_t>& keys, std::vector<uint32_t>& values, uint32_t key_bits) {
  RadixSort sort(context);
  sort_pairs(sort, keys, values, key_bits);
}

}  // namespace vkrt
