// vkrt bench-sort: the GPU radix sort against std::stable_sort of the same
// pairs on the host, measured side by side (a benchmark, not a test).
#include <cstdio>
#include <map>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "gpu/radix_sort.hpp"

namespace vkrt::cli {

namespace {
constexpr const char* DEFAULT_SIZES = "1048576,8388608";
constexpr uint32_t DEFAULT_REPS = 5;

// Median GPU ms per pass and in total, the sums per step over the passes,
// std::stable_sort's median and the ratio.
void print_sort(const SortBenchmark& b) {
  std::printf("sort %u pairs, %d-bit keys (random), %d reps, medians:\n", b.pairs, b.key_bits, b.reps);
  std::map<std::string, double> steps;  // sums of the medians per step, over passes
  for (const auto& [name, ms] : b.gpu_ms) {
    std::printf("  gpu %-16s %9.3f ms\n", name.c_str(), ms);
    steps[name.substr(0, name.find_first_of("0123456789"))] += ms;
  }
  for (const char* step : {"sort.hist", "sort.scan", "sort.scatter", "sort.unpack"})
    std::printf("  gpu all %-12s %9.3f ms\n", step, steps[step]);
  const double total = b.gpu_ms.empty() ? 0.0 : b.gpu_ms.back().second;
  std::printf("  std::stable_sort     %9.3f ms\n", b.host_ms);
  std::printf("  ratio stable_sort/gpu %8.2fx   (GPU result %s std::stable_sort)\n",
              total > 0 ? b.host_ms / total : 0.0, b.matches ? "matches" : "DIFFERS FROM");
}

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
  if (args.help()) return print_help(bench_sort_command(), args.help_all());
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
  std::printf("device: %s (%s)\n", context.info().name.c_str(), context.info().driver_info.c_str());
  if (!context.info().timestamp_valid_bits) std::printf("  (no timestamps: GPU times read 0)\n");
  for (uint32_t n : sizes)
    for (const SortBenchmark& b : benchmark_sort(context, n, int(reps))) print_sort(b);
  return 0;
}

}  // namespace vkrt::cli
