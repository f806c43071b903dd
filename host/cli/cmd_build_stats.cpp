// vkrt build-stats: per scene and builder, build times (GPU passes by
// timestamps, host wall time; median and min-max over --reps after one
// warm-up), nodes, depth, memory, SAH cost and its ratio to the CPU sweep SAH.
#include <cstdio>
#include <cstring>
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

// One row per scene and builder, under print_header's names: at most 118
// columns. The build time is the GPU timestamps' for GPU builders and the
// host's for CPU ones ("-" where a figure does not apply); spread is
// (max - min) / median of the timed builds; the passes follow on their own
// line; every figure is in the JSON.
void print_header() {
  std::printf("%-20s %-14s %9s %9s %9s %7s %9s %5s %8s %9s %7s\n", "scene", "builder", "triangles", "gpu ms",
              "host ms", "spread", "nodes", "depth", "MiB", "SAH", "x sweep");
}

void print(const Record& r) {
  const bool gpu = is_gpu_builder(parse_builder(r.builder));
  const Summary& timed = gpu ? r.gpu_ms : r.host_ms;
  char gpu_ms[16] = "-", spread[16] = "-";
  if (gpu) std::snprintf(gpu_ms, sizeof gpu_ms, "%.2f", r.gpu_ms.median);
  if (timed.median > 0) std::snprintf(spread, sizeof spread, "%.0f%%", 100.0 * (timed.max - timed.min) / timed.median);
  std::string scene = r.scene.substr(r.scene.find_last_of('/') + 1);
  if (scene.size() > 20) scene = "~" + scene.substr(scene.size() - 19);  // the end tells scenes apart
  std::printf("%-20s %-14s %9u %9s %9.2f %7s %9u %5u %8.2f %9.3f %7.3f\n", scene.c_str(), r.builder.c_str(),
              r.triangles, gpu_ms, r.host_ms.median, spread, r.metrics.nodes, r.metrics.max_depth,
              double(r.metrics.bytes) / (1 << 20), r.metrics.sah_cost, r.sah_ratio);
  if (!r.passes.empty()) {  // wrapped at 118 columns
    std::string line = "    passes (GPU ms):";
    for (const auto& [name, ms] : r.passes) {
      char item[64];
      std::snprintf(item, sizeof item, " %s %.2f", name.c_str(), ms);
      if (line.size() + std::strlen(item) > 118) {
        std::printf("%s\n", line.c_str());
        line = std::string(20, ' ');
      }
      line += item;
    }
    std::printf("%s\n", line.c_str());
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
  if (args.help()) return print_help(build_stats_command(), args.help_all());
  apply_quiet(args);
  if (args.positional().empty()) throw Error("build-stats needs at least one SCENE");
  if (auto json_path = args.value("--json")) prepare_output_file(*json_path);
  std::vector<BuilderKind> builders = parse_builder_list(args.value_or("--builder", all_builder_names()));
  uint32_t reps = args.uint_or("--reps", 5, 1, 1000);
  Context context(context_options(args));
  std::printf("device: %s (%s %s)\n", context.info().name.c_str(), context.info().driver_name.c_str(),
              context.info().driver_info.c_str());
  nlohmann::json records = nlohmann::json::array();
  print_header();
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
    write_text_file(*json, records.dump(1) + "\n");
  }
  return 0;
}

}  // namespace vkrt::cli
