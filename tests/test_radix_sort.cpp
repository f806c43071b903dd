// GPU radix sort (gpu/radix_sort.hpp) against std::stable_sort, element by
// element, keys and values (distinct values: stability shows in them), at
// awkward sizes, for 32/30-bit and 64/63-bit keys and key distributions
// that exercise duplicates and constant digits.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>
#include <tuple>

#include "gpu/radix_sort.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

// 1 << 20 for the full widths; the narrower ones stop at an odd 300007 (runtime).
const std::vector<uint32_t> SIZES = {0, 1, 2, 3, 19, 2001, 32767, 32769, 65537, 1u << 20};
const std::vector<uint32_t> SIZES_NARROW = {0, 1, 2, 3, 19, 2001, 32768, 65537, 300007};

// One per Context, destroyed with it (before its device).
RadixSort& shared_sort() { return test::context().per_context<RadixSort>(); }

uint64_t low_mask(uint32_t key_bits) { return key_bits >= 64 ? ~0ull : (1ull << key_bits) - 1; }

// Distinct values, so that any reordering of equal keys is visible.
std::vector<uint32_t> distinct_values(size_t n) {
  std::vector<uint32_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = uint32_t(i) * 2654435761u;  // odd multiplier: a bijection
  return v;
}

// ---- Reference: std::stable_sort by the low key_bits bits
template <typename Key>
std::vector<std::pair<Key, uint32_t>> reference_sort(const std::vector<Key>& keys, const std::vector<uint32_t>& values,
                                                     uint32_t key_bits) {
  std::vector<std::pair<Key, uint32_t>> pairs(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) pairs[i] = {keys[i], values[i]};
  uint64_t mask = low_mask(key_bits);
  std::stable_sort(pairs.begin(), pairs.end(),
                   [&](const auto& a, const auto& b) { return (a.first & mask) < (b.first & mask); });
  return pairs;
}

// Sorts on the GPU and compares every element with the reference.
template <typename Key>
void expect_matches_reference(RadixSort& sort, std::vector<Key> keys, uint32_t key_bits, const std::string& what) {
  std::vector<uint32_t> values = distinct_values(keys.size());
  auto expected = reference_sort(keys, values, key_bits);
  sort_on_gpu(sort, keys, values, key_bits);
  ASSERT_EQ(keys.size(), expected.size()) << what;
  size_t wrong = 0, first = 0;
  for (size_t i = 0; i < keys.size(); ++i)
    if (keys[i] != expected[i].first || values[i] != expected[i].second) first = wrong++ ? first : i;
  EXPECT_EQ(wrong, 0u) << what << ": first mismatch at " << first << " of " << keys.size()
                       << (wrong ? ": got key " + std::to_string(uint64_t(keys[first])) + " value " +
                                       std::to_string(values[first]) + ", want key " +
                                       std::to_string(uint64_t(expected[first].first)) + " value " +
                                       std::to_string(expected[first].second)
                                 : "");
}

// ---- Key distributions
enum class Distribution { Random, Sorted, Reversed, AllEqual, FewDistinct, ConstantMiddleByte };

std::vector<uint64_t> make_keys(Distribution d, uint32_t n, uint32_t key_bits, uint32_t seed) {
  std::mt19937_64 rng(seed);
  uint64_t mask = low_mask(key_bits);
  std::vector<uint64_t> keys(n);
  for (auto& k : keys) k = rng() & mask;
  uint64_t few[3] = {rng() & mask, rng() & mask, rng() & mask};
  switch (d) {
    case Distribution::Random: break;
    case Distribution::Sorted: std::sort(keys.begin(), keys.end()); break;
    case Distribution::Reversed: std::sort(keys.rbegin(), keys.rend()); break;
    case Distribution::AllEqual: std::fill(keys.begin(), keys.end(), few[0]); break;
    case Distribution::FewDistinct:
      for (auto& k : keys) k = few[rng() % 3];
      break;
    case Distribution::ConstantMiddleByte:  // digits 1 (and 5) are constant: those passes are copies
      for (auto& k : keys) k = ((k & ~0x0000ff000000ff00ull) | 0x00005a000000a500ull) & mask;
      break;
  }
  return keys;
}

struct Width {
  const char* name;
  uint32_t key_bits;
  bool keys64;
  const std::vector<uint32_t>* sizes;
};

const Width WIDTHS[] = {{"Bits32", 32, false, &SIZES},
                        {"Bits30", 30, false, &SIZES_NARROW},
                        {"Bits64", 64, true, &SIZES},
                        {"Bits63", 63, true, &SIZES_NARROW}};
const std::pair<Distribution, const char*> DISTRIBUTIONS[] = {
    {Distribution::Random, "Random"},     {Distribution::Sorted, "Sorted"},
    {Distribution::Reversed, "Reversed"}, {Distribution::AllEqual, "AllEqual"},
    {Distribution::FewDistinct, "FewDistinct"}, {Distribution::ConstantMiddleByte, "ConstantMiddleByte"}};

template <typename Key>
std::vector<Key> narrow(const std::vector<uint64_t>& keys) {
  return std::vector<Key>(keys.begin(), keys.end());
}

void check_sizes(RadixSort& sort, Distribution d, uint32_t key_bits, bool keys64, const std::vector<uint32_t>& sizes) {
  for (uint32_t n : sizes) {
    auto keys = make_keys(d, n, key_bits, 1000 + n);
    std::string what = "n=" + std::to_string(n) + " key_bits=" + std::to_string(key_bits);
    if (keys64) expect_matches_reference(sort, keys, key_bits, what);
    else expect_matches_reference(sort, narrow<uint32_t>(keys), key_bits, what);
  }
}

// ---- The reference itself, on a hand-checked example
TEST(RadixSortReference, SortsStablyByLowBits) {
  std::vector<uint32_t> keys = {5, 3, 0x105, 3, 1};
  std::vector<uint32_t> values = {0, 1, 2, 3, 4};
  auto sorted = reference_sort(keys, values, 8);  // 0x105 sorts as 5, after the first 5
  std::vector<std::pair<uint32_t, uint32_t>> want = {{1, 4}, {3, 1}, {3, 3}, {5, 0}, {0x105, 2}};
  EXPECT_EQ(sorted, want);
}

// ---- Every (width x distribution) at every size
class RadixSortCase : public testing::TestWithParam<std::tuple<Width, std::pair<Distribution, const char*>>> {};

TEST_P(RadixSortCase, MatchesStableSort) {
  const auto& [width, dist] = GetParam();
  check_sizes(shared_sort(), dist.first, width.key_bits, width.keys64, *width.sizes);
}

INSTANTIATE_TEST_SUITE_P(RadixSort, RadixSortCase,
                         testing::Combine(testing::ValuesIn(WIDTHS), testing::ValuesIn(DISTRIBUTIONS)),
                         [](const auto& info) {
                           return std::string(std::get<1>(info.param).second) + std::get<0>(info.param).name;
                         });

// ---- key_bits that leave a partial last digit or an odd number of passes
TEST(RadixSortKeyBits, PartialAndOddPassCounts) {
  for (uint32_t bits : {1u, 8u, 12u, 20u, 24u, 31u})
    check_sizes(shared_sort(), Distribution::Random, bits, false, {2, 19, 2001, 65537});
  for (uint32_t bits : {9u, 33u, 40u, 57u})
    check_sizes(shared_sort(), Distribution::Random, bits, true, {2, 19, 2001, 65537});
}

TEST(RadixSortKeyBits, HigherBitsAreIgnored) {
  auto keys = make_keys(Distribution::Random, 20000, 32, 7);  // bits above key_bits set at random
  expect_matches_reference(shared_sort(), narrow<uint32_t>(keys), 12, "32-bit keys, key_bits 12");
  keys = make_keys(Distribution::Random, 20000, 64, 8);
  expect_matches_reference(shared_sort(), keys, 44, "64-bit keys, key_bits 44");
}

// ---- Constant digits: found on the GPU (diff bits), result still exact
TEST(RadixSortSkip, ConstantDigitsAreDetectedAndCopied) {
  RadixSort& sort = shared_sort();
  Context& context = test::context();
  const uint32_t n = 100003;
  std::vector<uint64_t> keys = make_keys(Distribution::ConstantMiddleByte, n, 40, 11);  // digits 1, 5-7 constant
  std::vector<uint32_t> values = distinct_values(n);
  auto expected = reference_sort(keys, values, 64);
  uint64_t diff = 0;
  for (uint64_t k : keys) diff |= k ^ keys[0];

  RadixSortScratch scratch = sort.make_scratch(n, true);
  Buffer key_buffer = make_storage_buffer(context, std::span<const uint64_t>(keys));
  Buffer value_buffer = make_storage_buffer(context, std::span<const uint32_t>(values));
  context.submit_and_wait([&](VkCommandBuffer cmd) { sort.record(cmd, key_buffer, value_buffer, scratch, n, 64); });
  auto gpu_diff = download<uint32_t>(context, scratch.scratch, 2);
  EXPECT_EQ(gpu_diff[0], uint32_t(diff));
  EXPECT_EQ(gpu_diff[1], uint32_t(diff >> 32));
  EXPECT_EQ(diff & 0xffffff000000ff00ull, 0u) << "the test wants digits 1, 5, 6, 7 constant";
  EXPECT_NE(diff & 0x000000ffffff00ffull, 0u);
  auto got_keys = download<uint64_t>(context, key_buffer, n);
  auto got_values = download<uint32_t>(context, value_buffer, n);
  for (uint32_t i = 0; i < n; ++i) {
    ASSERT_EQ(got_keys[i], expected[i].first) << "at " << i;
    ASSERT_EQ(got_values[i], expected[i].second) << "at " << i;
  }
}

TEST(RadixSortRecord, ZeroAndOnePairRecordNothing) {
  RadixSort& sort = shared_sort();
  Context& context = test::context();
  std::vector<uint32_t> one = {42};
  Buffer keys = make_storage_buffer(context, std::span<const uint32_t>(one));
  Buffer values = make_storage_buffer(context, std::span<const uint32_t>(one));
  RadixSortScratch scratch = sort.make_scratch(1, false);
  GpuTimer timer(context, RadixSort::MAX_TIMER_MARKS);
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    sort.record(cmd, keys, values, scratch, 0, 32, &timer);
    sort.record(cmd, keys, values, scratch, 1, 32, &timer);
  });
  EXPECT_TRUE(timer.pass_ms().empty());  // no marks: nothing was recorded
  EXPECT_EQ(download<uint32_t>(context, keys, 1)[0], 42u);
}

// ---- The configuration GPUs get (16 invocations per tile) and the one
// without shaderInt64, both run here on lavapipe
TEST(RadixSortConfig, SixteenInvocationsPerTile) {
  RadixSort sort(test::context(), {16, true});
  ASSERT_EQ(sort.workgroup_size(), 16u);
  check_sizes(sort, Distribution::FewDistinct, 32, false, {3, 2001, 65537});
  check_sizes(sort, Distribution::Random, 63, true, {19, 65537});
}

TEST(RadixSortConfig, WithoutInt64) {
  RadixSort sort(test::context(), {0, false});
  ASSERT_FALSE(sort.uses_int64());
  check_sizes(sort, Distribution::Random, 30, false, {19, 65537});
  check_sizes(sort, Distribution::Reversed, 64, true, {2001, 65537});
}

TEST(RadixSortConvenience, ContextOverloadSorts) {
  std::vector<uint32_t> keys = {3, 1, 2, 1}, values = {0, 1, 2, 3};
  sort_on_gpu(test::context(), keys, values, 32);
  EXPECT_EQ(keys, (std::vector<uint32_t>{1, 1, 2, 3}));
  EXPECT_EQ(values, (std::vector<uint32_t>{1, 3, 2, 0}));
}

}  // namespace
}  // namespace vkrt
