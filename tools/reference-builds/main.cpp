// vkrt-reference-builds SCENE... [--reps N] [--json FILE] [--device NAME|INDEX] [--validation]
//
// For each scene, on this machine in one run: the BVH build times of
//   - Embree 3 at build quality LOW, MEDIUM and HIGH on 1 and 2 threads
//     (rtcCommitScene wall time),
//   - the Vulkan driver's bottom-level acceleration structure build,
//     PREFER_FAST_BUILD and PREFER_FAST_TRACE (GPU timestamps around
//     vkCmdBuildAccelerationStructuresKHR, and host wall time),
//   - our GPU LBVH, 30-bit and 63-bit Morton codes (GPU timestamps of the
//     passes, host wall time of the submission),
// each the median (and min-max) of --reps builds after one warm-up, and the
// ratios LBVH / driver AS and LBVH / Embree LOW on 2 threads.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "check.hpp"
#include "embree_build.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/driver_as_build.hpp"
#include "scene/load_scene.hpp"
#include "util/summary.hpp"
#include "vk/context.hpp"

namespace vkrt::reference {
namespace {

constexpr const char* USAGE =
    "usage: vkrt-reference-builds SCENE... [--reps N] [--json FILE] [--device NAME|INDEX] [--validation]\n"
    "  Build times on this machine of Embree 3 (LOW/MEDIUM/HIGH x 1/2 threads), the Vulkan driver's\n"
    "  acceleration structure build (fast build, fast trace) and our GPU LBVH (lbvh, lbvh63):\n"
    "  median and min-max of N builds (default 5) after one warm-up.\n";

struct UsageError : Error {
  using Error::Error;
};

struct Options {
  std::vector<std::string> scenes;
  int reps = 5;
  std::string json;
  ContextOptions context;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--reps") {
      std::string v = value();
      char* end = nullptr;
      long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 1 || n > 1000)
        throw UsageError("option --reps must be an integer in [1, 1000], got '" + v + "'");
      o.reps = int(n);
    } else if (a == "--json") {
      o.json = value();
    } else if (a == "--device") {
      o.context.device = value();
    } else if (a == "--validation") {
      o.context.validation = true;
    } else if (a == "-h" || a == "--help") {
      std::fputs(USAGE, stdout);
      std::exit(0);
    } else if (a.size() > 1 && a[0] == '-') {
      throw UsageError("unknown option " + a);
    } else {
      o.scenes.push_back(a);
    }
  }
  if (o.scenes.empty()) throw UsageError("no SCENE given");
  return o;
}

// One row of the table and one JSON record.
struct Record {
  std::string builder;
  int threads = 0;          // Embree only
  bool gpu = false;         // build_ms is GPU timestamp time (host_ms: wall time)
  double build_ms = 0, build_ms_min = 0, build_ms_max = 0, host_ms = 0;
  uint64_t as_bytes = 0, scratch_bytes = 0;  // driver AS only
};

Record measure_lbvh(Context& context, const Scene& scene, BuilderKind kind, int reps) {
  std::vector<double> gpu, host;
  for (int rep = 0; rep <= reps; ++rep) {  // rep 0 is the warm-up
    BuiltBvh built = build_bvh(context, scene, kind);
    if (rep == 0) continue;
    gpu.push_back(built.gpu_ms);
    host.push_back(built.host_ms);
  }
  Record r;
  r.builder = builder_name(kind);
  r.gpu = true;
  Summary g = summarize(gpu);
  r.build_ms = g.median;
  r.build_ms_min = g.min;
  r.build_ms_max = g.max;
  r.host_ms = summarize(host).median;
  return r;
}

const Record* find(const std::vector<Record>& records, const std::string& builder, int threads = 0) {
  for (const auto& r : records)
    if (r.builder == builder && r.threads == threads) return &r;
  return nullptr;
}

void print_table(const std::vector<Record>& records) {
  std::printf("  %-22s %7s %12s %23s %12s\n", "builder", "threads", "build ms", "min-max", "host ms");
  for (const auto& r : records) {
    char range[64];
    std::snprintf(range, sizeof range, "%.3f-%.3f", r.build_ms_min, r.build_ms_max);
    char threads[16];
    std::snprintf(threads, sizeof threads, r.threads ? "%d" : "-", r.threads);
    std::printf("  %-22s %7s %12.3f %23s %12.3f%s\n", r.builder.c_str(), threads, r.build_ms, range, r.host_ms,
                r.gpu ? "   (build ms: GPU timestamps)" : "");
  }
}

void print_ratios(const std::vector<Record>& records) {
  // Ratios > 1: ours is slower. GPU: timestamp times; host: wall times (for
  // Embree both are its rtcCommitScene wall time).
  std::printf("  ratios (GPU ms / host ms):\n");
  const Record* embree = find(records, "embree-low", 2);
  for (const char* ours : {"lbvh", "lbvh63"}) {
    const Record* r = find(records, ours);
    if (!r) continue;
    std::vector<std::pair<std::string, const Record*>> refs = {
        {"driver-as-fast-build", find(records, "driver-as-fast-build")},
        {"driver-as-fast-trace", find(records, "driver-as-fast-trace")},
        {"embree-low 2 threads", embree}};
    for (const auto& [name, ref] : refs) {
      if (!ref || !(ref->build_ms > 0) || !(ref->host_ms > 0)) continue;
      std::printf("    %-7s / %-21s %8.2fx / %8.2fx\n", ours, name.c_str(), r->build_ms / ref->build_ms,
                  r->host_ms / ref->host_ms);
    }
  }
}

int run(int argc, char** argv) {
  Options options = parse(argc, argv);
  options.context.ray_query = true;
  Context context(options.context);
  const DeviceInfo& d = context.info();
  std::printf("device: %s (%s, %s %s); Embree %s; median of %d builds after one warm-up\n", d.name.c_str(),
              d.type.c_str(), d.driver_name.c_str(), d.driver_info.c_str(), embree_version().c_str(), options.reps);
  if (d.type == "cpu")
    std::printf("note: %s is a CPU device: its \"GPU\" times are CPU times (LP_NUM_THREADS for lavapipe)\n",
                d.name.c_str());

  nlohmann::json json = nlohmann::json::array();
  for (const auto& path : options.scenes) {
    Scene scene = load_scene(path);
    const uint32_t triangles = scene.triangle_count();
    std::printf("\n%s: %u triangles\n", path.c_str(), triangles);
    std::fflush(stdout);
    std::vector<Record> records;

    for (int threads : {1, 2})
      for (EmbreeQuality q : {EmbreeQuality::Low, EmbreeQuality::Medium, EmbreeQuality::High}) {
        EmbreeTiming t = time_embree_build(scene.positions, q, threads, options.reps);
        Record r;
        r.builder = std::string("embree-") + embree_quality_name(q);
        r.threads = threads;
        r.build_ms = t.ms;
        r.build_ms_min = t.ms_min;
        r.build_ms_max = t.ms_max;
        r.host_ms = t.ms;
        records.push_back(r);
      }

    for (bool fast_trace : {false, true}) {
      std::string why;
      auto t = time_driver_as_build(context, scene.positions, fast_trace, options.reps, &why);
      const char* name = fast_trace ? "driver-as-fast-trace" : "driver-as-fast-build";
      if (!t) {
        std::printf("  %s: unavailable: %s\n", name, why.c_str());
        continue;
      }
      Record r;
      r.builder = name;
      r.gpu = true;
      r.build_ms = t->gpu_ms;
      r.build_ms_min = t->gpu_ms_min;
      r.build_ms_max = t->gpu_ms_max;
      r.host_ms = t->host_ms;
      r.as_bytes = t->as_bytes;
      r.scratch_bytes = t->scratch_bytes;
      records.push_back(r);
    }

    if (triangles > 0)
      for (BuilderKind kind : {BuilderKind::Lbvh30, BuilderKind::Lbvh63})
        records.push_back(measure_lbvh(context, scene, kind, options.reps));

    print_table(records);
    print_ratios(records);
    std::fflush(stdout);

    for (const auto& r : records) {
      nlohmann::json j = {{"scene", path},
                          {"triangles", triangles},
                          {"builder", r.builder},
                          {"build_ms", r.build_ms},
                          {"build_ms_min", r.build_ms_min},
                          {"build_ms_max", r.build_ms_max},
                          {"host_ms", r.host_ms},
                          {"gpu_timestamps", r.gpu},
                          {"device", d.name}};
      if (r.threads) j["threads"] = r.threads;
      if (r.as_bytes) {
        j["as_bytes"] = r.as_bytes;
        j["scratch_bytes"] = r.scratch_bytes;
      }
      json.push_back(j);
    }
  }

  if (!options.json.empty()) {
    std::ofstream out(options.json);
    if (!out) throw Error("cannot write " + options.json);
    out << json.dump(2) << "\n";
    if (!out) throw Error("error writing " + options.json);
    std::printf("\nwrote %s\n", options.json.c_str());
  }
  if (context.instance().validation_message_count() > 0) {
    std::fprintf(stderr, "vkrt-reference-builds: error: %zu Vulkan validation message(s)\n",
                 context.instance().validation_message_count());
    return 3;
  }
  return 0;
}

}  // namespace
}  // namespace vkrt::reference

int main(int argc, char** argv) {
  try {
    return vkrt::reference::run(argc, argv);
  } catch (const vkrt::reference::UsageError& e) {
    std::fprintf(stderr, "vkrt-reference-builds: error: %s\n%s", e.what(), vkrt::reference::USAGE);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vkrt-reference-builds: error: %s\n", e.what());
    return 1;
  }
}
