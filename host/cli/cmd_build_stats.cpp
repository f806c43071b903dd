// vkrt build-stats: per scene and builder, build times (GPU passes by
// timestamps, host wall time; median and min-max over --reps after one
// warm-up), nodes, depth, memory, SAH cost and its ratio to the CPU sweep SAH;
// for an instanced scene also its two levels (docs/bvh.md "Two levels").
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
#include "gpu/two_level_accel.hpp"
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

// What every row starts with: the scene's file name (its end when longer
// than 20 columns: the end tells scenes apart), the GPU time ("-" for a
// CPU builder) and the spread of the timed figure.
struct RowStart {
  std::string scene;
  char gpu_ms[16] = "-", spread[16] = "-";
};

RowStart row_start(const std::string& scene_path, const std::string& builder, const Summary& gpu_ms,
                   const Summary& host_ms) {
  RowStart row;
  const bool gpu = is_gpu_builder(parse_builder(builder));
  const Summary& timed = gpu ? gpu_ms : host_ms;
  if (gpu) std::snprintf(row.gpu_ms, sizeof row.gpu_ms, "%.2f", gpu_ms.median);
  if (timed.median > 0)
    std::snprintf(row.spread, sizeof row.spread, "%.0f%%", 100.0 * (timed.max - timed.min) / timed.median);
  row.scene = scene_path.substr(scene_path.find_last_of('/') + 1);
  if (row.scene.size() > 20) row.scene = "~" + row.scene.substr(row.scene.size() - 19);
  return row;
}

void print(const Record& r) {
  const RowStart s = row_start(r.scene, r.builder, r.gpu_ms, r.host_ms);
  std::printf("%-20s %-14s %9u %9s %9.2f %7s %9u %5u %8.2f %9.3f %7.3f\n", s.scene.c_str(), r.builder.c_str(),
              r.triangles, s.gpu_ms, r.host_ms.median, s.spread, r.metrics.nodes, r.metrics.max_depth,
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

// Two levels (gpu/two_level_accel.hpp) with one builder for both the
// meshes and (the LBVH, always) the instances: one warm-up, then `reps`
// timed builds. gpu_ms, host_ms and bytes are the totals, each level's
// beside them.
struct TwoLevelRecord {
  std::string scene, builder;
  uint64_t triangles = 0;  // flattened
  size_t meshes = 0, instances = 0;
  Summary gpu_ms, host_ms, bottom_gpu_ms, bottom_host_ms, top_gpu_ms, top_host_ms;
  uint64_t bottom_bytes = 0, top_bytes = 0, bottom_nodes = 0, top_nodes = 0, bottom_triangles = 0;
  uint64_t device_bytes = 0;
};

TwoLevelRecord measure_two_level(Context& context, const Scene& scene, BuilderKind kind, uint32_t reps) {
  const InstancedGeometry& g = *scene.instances;
  TwoLevelRecord r{scene.source, builder_name(kind), g.triangle_count(), g.meshes.size(), g.instances.size()};
  std::vector<double> gpu, host, bottom_gpu, bottom_host, top_gpu, top_host;
  for (uint32_t rep = 0; rep <= reps; ++rep) {
    const TwoLevelBuild b = build_two_level(context, g, kind, Accel::Bvh2);
    if (rep == 0) {  // the warm-up: sizes
      r.bottom_bytes = bottom_level_bytes(b);
      r.top_bytes = top_level_bytes(b);
      r.bottom_nodes = b.accel.node_count;
      r.bottom_triangles = b.accel.triangle_count;
      r.top_nodes = b.accel.top->node_count;
      r.device_bytes = b.bytes();
      continue;
    }
    bottom_gpu.push_back(b.bottom_gpu_ms);
    top_gpu.push_back(b.top_gpu_ms);
    gpu.push_back(b.gpu_ms());
    bottom_host.push_back(b.bottom_host_ms + b.gather_ms);
    top_host.push_back(b.top_host_ms);
    host.push_back(b.bottom_host_ms + b.gather_ms + b.top_host_ms);
  }
  r.gpu_ms = summarize(gpu);
  r.host_ms = summarize(host);
  r.bottom_gpu_ms = summarize(bottom_gpu);
  r.bottom_host_ms = summarize(bottom_host);
  r.top_gpu_ms = summarize(top_gpu);
  r.top_host_ms = summarize(top_host);
  return r;
}

nlohmann::json to_json(const TwoLevelRecord& r) {
  return {{"scene", r.scene},
          {"builder", r.builder},
          {"instances_mode", "two-level"},
          {"triangles", r.triangles},
          {"meshes", r.meshes},
          {"instances", r.instances},
          {"gpu_ms", r.gpu_ms.median},
          {"host_ms", r.host_ms.median},
          {"bytes", r.bottom_bytes + r.top_bytes},
          {"device_bytes", r.device_bytes},
          {"bottom", {{"gpu_ms", r.bottom_gpu_ms.median}, {"host_ms", r.bottom_host_ms.median},
                      {"bytes", r.bottom_bytes}, {"nodes", r.bottom_nodes}, {"triangles", r.bottom_triangles}}},
          {"top", {{"gpu_ms", r.top_gpu_ms.median}, {"host_ms", r.top_host_ms.median}, {"bytes", r.top_bytes},
                   {"nodes", r.top_nodes}, {"instances", r.instances}}}};
}

// The build-stats row of a two-level record (builder "NAME 2L"; no depth
// or SAH cost: "-"), then each level on a line.
void print(const TwoLevelRecord& r) {
  const RowStart s = row_start(r.scene, r.builder, r.gpu_ms, r.host_ms);
  const std::string builder = r.builder + " 2L";
  std::printf("%-20s %-14s %9llu %9s %9.2f %7s %9llu %5s %8.2f %9s %7s\n", s.scene.c_str(), builder.c_str(),
              (unsigned long long)r.triangles, s.gpu_ms, r.host_ms.median, s.spread,
              (unsigned long long)(r.bottom_nodes + r.top_nodes), "-",
              double(r.bottom_bytes + r.top_bytes) / (1 << 20), "-", "-");
  std::printf("    bottom: %zu meshes, %llu triangles, %llu nodes, %.2f MiB, %.2f ms GPU, %.2f ms host\n", r.meshes,
              (unsigned long long)r.bottom_triangles, (unsigned long long)r.bottom_nodes,
              double(r.bottom_bytes) / (1 << 20), r.bottom_gpu_ms.median, r.bottom_host_ms.median);
  std::printf("    top: %zu instances, %llu nodes, %.3f MiB, %.2f ms GPU, %.2f ms host (boxes, upload, LBVH)\n",
              r.instances, (unsigned long long)r.top_nodes, double(r.top_bytes) / (1 << 20), r.top_gpu_ms.median,
              r.top_host_ms.median);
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
    Scene scene = load_scene_logged(path, args, true);
    // Both forms side by side where the scene has both: flattened (unless
    // --instances two-level or too large to flatten), and two levels.
    const bool flattened = !scene.positions.empty() && load_options(args).instances != InstancesMode::TwoLevel;
    double sweep_cost = 0;
    if (flattened)
      sweep_cost = compute_metrics(build_cpu_bvh(make_build_input(scene.positions), CpuBuilder::SahSweep)).sah_cost;
    for (BuilderKind kind : builders) {
      if (flattened) {
        Record r = measure_build(context, scene, kind, reps);
        r.sah_ratio = sweep_cost > 0 ? r.metrics.sah_cost / sweep_cost : 0.0;
        print(r);
        nlohmann::json j = to_json(r);
        j["instances_mode"] = "flatten";
        records.push_back(j);
      }
      if (scene.instances) {
        const TwoLevelRecord r = measure_two_level(context, scene, kind, reps);
        print(r);
        records.push_back(to_json(r));
      }
    }
  }
  if (auto json = args.value("--json")) {
    write_text_file(*json, records.dump(1) + "\n");
  }
  return 0;
}

}  // namespace vkrt::cli
