// vkrt bench-sort: the GPU radix sort against std::stable_sort of the same
// pairs on the host, measured side by side (a benchmark, not a test).
#include <cstdio>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "gpu/radix_sort.hpp"

namespace vkrt::cli {

int run_bench_sort(int argc, char** argv) {
  Args args(argc, argv, 2, with_common_valued({"--n", "--reps"}), with_common_flags({}));
  uint32_t reps = args.uint_or("--reps", 5, 1, 1000);
  std::vector<uint32_t> sizes;
  std::stringstream list(args.value_or("--n", "1048576,8388608"));
  for (std::string item; std::getline(list, item, ',');) {
    char* end = nullptr;
    unsigned long long n = std::strtoull(item.c_str(), &end, 10);
    if (item.empty() || *end || n == 0 || n > (1ull << 26)) throw Error("--n: '" + item + "' is not a size in [1, 2^26]");
    sizes.push_back(uint32_t(n));
  }
  Context context(context_options(args));
  for (uint32_t n : sizes) print_sort_benchmark(context, n, int(reps));
  return 0;
}

}  // namespace vkrt::cli
