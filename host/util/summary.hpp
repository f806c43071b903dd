// Median, min, max and 95th percentile of repeated measurements (all zero
// for none). The percentile is the nearest-rank one: the smallest value
// that at least 95% of the values do not exceed.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace vkrt {

struct Summary {
  double median = 0, min = 0, max = 0, p95 = 0;
};

inline Summary summarize(std::vector<double> values) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  size_t n = values.size();
  double median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  size_t rank = size_t(std::ceil(0.95 * double(n)));  // 1-based
  return {median, values.front(), values.back(), values[std::max<size_t>(rank, 1) - 1]};
}

}  // namespace vkrt
