// vkrt build-stats: per scene and builder, build times (GPU passes by
// timestamps, host wall time; median and min-max over --reps after one
// warm-up), nodes, depth, memory, SAH cost and its ratio to the CPU sweep SAH.
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bvh/metrics.hpp"
#include "cli/build_measure.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "io/output_path.hpp"
#include "gpu/build_bvh.hpp"
#include "util/summary.hpp"

namespace vkrt::cli {
namespace {

using Record = BuildMeasurement;

nlohmann::json to_json(const Record& r) {
  return {{"scene", r.scene},
          {"builder", r.builder},
          {"triangles", r.triangles},
          {"gpu_ms", r.gpu_ms.median},
          {"gpu_ms_min", r.gpu_ms.min},
          {"gpu_ms_max", r.gpu_ms.max},
          {"host_ms", r.host_ms.median},
          {"host_ms_min", r.host_ms.min},
          {"host_ms_max", r.host_ms.max},
          {"passes", r.passes},
          {"nodes", r.metrics.nodes},
          {"leaves", r.metrics.leaves},
          {"leaf_size_histogram", r.metrics.leaf_size_histogram},
          {"depth", r.metrics.max_depth},
          {"bytes", r.metrics.bytes},
          {"sah_cost", r.metrics.sah_cost},
          {"sah_ratio", r.sah_ratio}};
}

void print(const Record& r) {
  std::printf("%-28s %-15s %9u  gpu %8.2f ms [%7.2f-%7.2f]  host %8.2f ms [%7.2f-%7.2f]  nodes %8u  depth %3u  "
              "%7.2f MiB  SAH %8.3f (x%.3f)\n",
              r.scene.substr(r.scene.find_last_of('/') + 1).c_str(), r.builder.c_str(), r.triangles, r.gpu_ms.median,
              r.gpu_ms.min, r.gpu_ms.max, r.host_ms.median, r.host_ms.min, r.host_ms.max, r.metrics.nodes,
              r.metrics.max_depth, double(r.metrics.bytes) / (1 << 20), r.metrics.sah_cost, r.sah_ratio);
  if (!r.passes.empty()) {
    std::printf("%44s", "passes:");
    for (const auto& [name, ms] : r.passes) std::printf(" %s %.2f", name.c_str(), ms);
    std::printf(" ms\n");
  }
}

}  // namespace

Command build_stats_command() {
  return {"build-stats", "SCENE... [options]",
          "Build each scene with each builder: times per pass, nodes, depth, memory, SAH cost.",
          "docs/bvh.md explains the figures.",
          std::vector<Option>{{"--builder", "LIST", "comma-separated builders: " + spaced_list(all_builder_names()), "all"},
                              {"--reps", "R", "timed builds per builder after a warm-up (medians), 1 to 1000", "5"},
                              {"--json", "FILE", "also write the records as JSON (docs/formats.md)", "none"}} +
              quiet_option() + load_option_group() + device_option_group(),
          ""};
}

int run_build_stats(int argc, char** argv) {
  Args args(argc, argv, 2, build_stats_command());
  if (args.help()) return print_help(build_stats_command());
  apply_quiet(args);
  if (args.positional().empty()) throw Error("build-stats needs at least one SCENE");
  if (auto json_path = args.value("--json")) prepare_output_file(*json_path);
  std::vector<BuilderKind> builders = parse_builder_list(args.value_or("--builder", all_builder_names()));
  uint32_t reps = args.uint_or("--reps", 5, 1, 1000);
  Context context(context_options(args));
  std::printf("device: %s (%s %s)\n", context.info().name.c_str(), context.info().driver_name.c_str(),
              context.info().driver_info.c_str());
  nlohmann::json records = nlohmann::json::array();
  for (const std::string& path : args.positional()) {
    Scene scene = load_scene_logged(path, args);
    double sweep_cost = compute_metrics(build_cpu_bvh(make_build_input(scene.positions), CpuBuilder::SahSweep)).sah_cost;
    for (BuilderKind kind : builders) {
      Record r = measure_build(context, scene, kind, reps);
      r.sah_ratio = sweep_cost > 0 ? r.metrics.sah_cost / sweep_cost : 0.0;
      print(r);
      records.push_back(to_json(r));
    }
  }
  if (auto json = args.value("--json")) {
    std::ofstream out(*json);
    if (!out) throw Error(*json + ": cannot create file");
    out << records.dump(1) << "\n";
  }
  return 0;
}

}  // namespace vkrt::cli
