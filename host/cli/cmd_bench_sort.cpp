// vkrt bench-sort: the GPU radix sort against std::stable_sort of the same
// pairs on the host, measured side by side (a benchmark, not a test).
#include <cstdio>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "gpu/radix_sort.hpp"

namespace vkrt::cli {

namespace {
constexpr const char* DEFAULT_SIZES = "1048576,8388608";
constexpr uint32_t DEFAULT_REPS = 5;
}  // namespace

Command bench_sort_command() {
  return {"bench-sort", "[options]",
          "Time the GPU radix sort against std::stable_sort on the host.",
          "The same key-value pairs, side by side.",
          std::vector<Option>{{"--n", "N,N...", "numbers of pairs, each 1 to 2^26", DEFAULT_SIZES},
                              {"--reps", "R", "timed repetitions per size (the median is printed), 1 to 1000",
                               std::to_string(DEFAULT_REPS)}} +
              quiet_option() + device_option_group(),
          ""};
}

int run_bench_sort(int argc, char** argv) {
  Args args(argc, argv, 2, bench_sort_command());
  if (args.help()) return print_help(bench_sort_command());
  apply_quiet(args);
  uint32_t reps = args.uint_or("--reps", DEFAULT_REPS, 1, 1000);
  std::vector<uint32_t> sizes;
  std::stringstream list(args.value_or("--n", DEFAULT_SIZES));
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
