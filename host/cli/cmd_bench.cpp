// vkrt bench: every builder through the same scenes, the same rays and the
// same traversal kernel, beside the references a user would pick instead
// (Embree 3, the Vulkan driver's acceleration structures), in one run.
//
// Per scene: the rays are made once (bench_rays.hpp) with their
// double-precision reference hits; per builder: build times (median and
// min-max of --reps after a warm-up), memory, nodes, depth, SAH cost and its
// ratio to the sweep SAH; then the trace of each ray set by the GPU
// traversal kernel (Mrays/s from timestamps, nodes and triangles per ray)
// and its agreement with the reference, ray by ray.
#include <cstdio>
#include <ctime>
#include <fstream>
#include <numeric>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bvh/lbvh_reference.hpp"
#include "bvh/metrics.hpp"
#include "cli/build_measure.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "gpu/driver_as_build.hpp"
#include "gpu/trace_pass.hpp"
#include "render/bench_rays.hpp"
#include "util/summary.hpp"
#ifdef VKRT_HAVE_EMBREE
#include "ref/embree_reference.hpp"
#endif

namespace vkrt::cli {
namespace {

using nlohmann::json;

// One ray set of a scene: its rays, reference hits and query kind.
struct RaySet {
  const char* name;
  const std::vector<Ray>* rays;
  const std::vector<RefHit>* ref;
  bool any_hit;
};

struct Options {
  std::vector<BuilderKind> builders;
  bool embree = true, driver = true;
  std::vector<std::string> ray_sets;
  uint32_t reps = 5, width = 1024, height = 1024;
};

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

Options parse_options(const Args& args) {
  Options o;
  std::string builders;
  o.embree = o.driver = false;
  for (const std::string& name : split_list(args.value_or("--builders", all_builder_names() + ",embree,driver-as"))) {
    if (name == "embree") o.embree = true;
    else if (name == "driver-as") o.driver = true;
    else builders += name + ",";
  }
  if (!builders.empty()) o.builders = parse_builder_list(builders);
  for (const std::string& name : split_list(args.value_or("--rays", "primary,shadow,diffuse"))) {
    if (name != "primary" && name != "shadow" && name != "diffuse")
      throw Error("--rays: unknown ray set '" + name + "' (known: primary, shadow, diffuse)");
    o.ray_sets.push_back(name);
  }
  o.reps = args.uint_or("--reps", 5, 1, 1000);
  const std::string size = args.value_or("--size", "1024");
  unsigned w = 0, h = 0;
  char x = 0, rest = 0;
  int n = std::sscanf(size.c_str(), "%u%c%u%c", &w, &x, &h, &rest);
  if (n == 1) h = w;
  else if (n != 3 || x != 'x') throw Error("--size must be W or WxH, got '" + size + "'");
  if (w < 1 || h < 1 || w > 8192 || h > 8192) throw Error("--size: W and H must be in [1, 8192]");
  o.width = w;
  o.height = h;
  return o;
}

std::vector<RaySet> ray_sets(const BenchRays& rays, const Options& o) {
  std::vector<RaySet> out;
  for (const std::string& name : o.ray_sets) {
    if (name == "primary") out.push_back({"primary", &rays.primary, &rays.primary_ref, false});
    if (name == "shadow") out.push_back({"shadow", &rays.shadow, &rays.shadow_ref, true});
    if (name == "diffuse") out.push_back({"diffuse", &rays.diffuse, &rays.diffuse_ref, false});
  }
  return out;
}

HitComparison agreement(const Scene& scene, const RaySet& set, const std::vector<Hit>& hits) {
  HitComparison cmp;
  for (size_t i = 0; i < hits.size(); ++i) {
    if (set.any_hit) compare_occlusion(scene.positions, (*set.rays)[i], hits[i], (*set.ref)[i], cmp);
    else compare_hit(scene.positions, (*set.rays)[i], hits[i], (*set.ref)[i], cmp);
  }
  return cmp;
}

// The trace figures of one ray set, added to record r: mrays, per_rays, and
// the agreement totals (false_miss, false_hit, wrong_prim, edge_ambiguous).
void add_trace(json& r, const Scene& scene, const RaySet& set, const std::vector<Hit>& hits, double ms,
               std::optional<double> nodes_per_ray, std::optional<double> tris_per_ray) {
  const HitComparison cmp = agreement(scene, set, hits);
  const double mrays = ms > 0 ? double(set.rays->size()) / (ms * 1e3) : 0.0;
  r["mrays"][set.name] = mrays;
  json& p = r["per_rays"][set.name];
  p = {{"rays", set.rays->size()}, {"ms", ms}, {"mrays", mrays}, {"false_miss", cmp.false_miss},
       {"false_hit", cmp.false_hit}, {"wrong_prim", cmp.wrong_prim}, {"edge_ambiguous", cmp.edge_ambiguous},
       {"ties", cmp.ties}};
  if (nodes_per_ray) p["nodes_per_ray"] = *nodes_per_ray;
  if (tris_per_ray) p["tris_per_ray"] = *tris_per_ray;
  if (std::string(set.name) == "primary") {
    r["nodes_per_ray"] = nodes_per_ray ? json(*nodes_per_ray) : json(nullptr);
    r["tris_per_ray"] = tris_per_ray ? json(*tris_per_ray) : json(nullptr);
  }
  for (const char* k : {"false_miss", "false_hit", "wrong_prim", "edge_ambiguous"})
    r[k] = r.value(k, uint64_t(0)) + p[k].get<uint64_t>();
}

// The fields every record has, with null where they do not apply.
json base_record(const Scene& scene, const std::string& builder, const std::string& kind, const Context& context) {
  char date[32];
  std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M", std::gmtime(&now));
  double load = 0;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = 0;
    std::fclose(f);
  }
  const DeviceInfo& d = context.info();
  json r = {{"scene", scene.source}, {"triangles", scene.triangle_count()}, {"builder", builder}, {"kind", kind},
            {"device", d.name + " (" + d.driver_name + " " + d.driver_info + ")"}, {"date", date},
            {"load", load}};
  for (const char* k : {"build_ms", "build_ms_min", "build_ms_max", "host_ms", "bytes", "nodes", "depth", "sah_cost",
                        "sah_ratio", "nodes_per_ray", "tris_per_ray"})
    r[k] = nullptr;
  r["mrays"] = json::object();
  r["per_rays"] = json::object();
  for (const char* k : {"false_miss", "false_hit", "wrong_prim", "edge_ambiguous"}) r[k] = uint64_t(0);
  return r;
}

void set_build(json& r, const Summary& ms) {
  r["build_ms"] = ms.median;
  r["build_ms_min"] = ms.min;
  r["build_ms_max"] = ms.max;
}

std::string fmt(const json& v, const char* f = "%.2f") {
  if (v.is_null()) return "-";
  char b[32];
  std::snprintf(b, sizeof(b), f, v.get<double>());
  return b;
}

void print_record(const json& r) {
  if (r.contains("skipped")) {
    std::printf("  %-22s skipped: %s\n", r["builder"].get<std::string>().c_str(),
                r["skipped"].get<std::string>().c_str());
    return;
  }
  char name[64];
  std::snprintf(name, sizeof(name), "%s%s", r["builder"].get<std::string>().c_str(),
                r.contains("threads") ? (r["threads"].get<int>() == 1 ? " 1t" : " 2t") : "");
  std::printf("  %-22s build %9s ms [%s-%s]  %7s MiB  SAH x%s  Mrays/s", name, fmt(r["build_ms"]).c_str(),
              fmt(r["build_ms_min"]).c_str(), fmt(r["build_ms_max"]).c_str(),
              r["bytes"].is_null() ? "-" : fmt(json(r["bytes"].get<double>() / (1 << 20))).c_str(),
              fmt(r["sah_ratio"], "%.3f").c_str());
  for (const char* set : {"primary", "shadow", "diffuse"})
    if (r["mrays"].contains(set)) std::printf(" %s %s", set, fmt(r["mrays"][set]).c_str());
  std::printf("  nodes/ray %s tris/ray %s  miss/hit/prim %llu/%llu/%llu", fmt(r["nodes_per_ray"], "%.1f").c_str(),
              fmt(r["tris_per_ray"], "%.1f").c_str(), (unsigned long long)r["false_miss"].get<uint64_t>(),
              (unsigned long long)r["false_hit"].get<uint64_t>(), (unsigned long long)r["wrong_prim"].get<uint64_t>());
  uint64_t differ = 0, ours_right = 0;
  for (const auto& [set, p] : r["per_rays"].items()) {
    differ += p.value("embree_differs", uint64_t(0));
    ours_right += p.value("embree_differs_ours_right", uint64_t(0));
  }
  if (differ) std::printf("  vs Embree: %llu differ, reference sides with us on %llu", (unsigned long long)differ,
                          (unsigned long long)ours_right);
  std::printf("\n");
  std::fflush(stdout);
}

// Embree MEDIUM's hits on 2 threads, per ray set: a second, independent
// reference (empty without Embree).
std::vector<std::vector<Hit>> second_reference(const Scene& scene, const std::vector<RaySet>& sets) {
  std::vector<std::vector<Hit>> out;
#ifdef VKRT_HAVE_EMBREE
  EmbreeReference embree(scene.positions, 2);
  embree.build(EmbreeQuality::Medium);
  for (const RaySet& set : sets) out.push_back(embree.trace(*set.rays, set.any_hit, 2, nullptr));
#else
  (void)scene;
  (void)sets;
#endif
  return out;
}

// Rays where our hit differs from Embree's (another primitive, or for shadow
// rays occluded or not), and how many of them the double-precision
// reference decides for us.
void add_second_reference(json& r, const RaySet& set, const std::vector<Hit>& ours, const std::vector<Hit>& embree) {
  uint64_t differ = 0, ours_right = 0;
  for (size_t i = 0; i < ours.size(); ++i) {
    const bool o = ours[i].prim != gpu::HIT_NONE, e = embree[i].prim != gpu::HIT_NONE;
    const bool same = set.any_hit ? o == e : ours[i].prim == embree[i].prim;
    if (same) continue;
    ++differ;
    const uint32_t ref = (*set.ref)[i].prim;
    if (set.any_hit ? o == (ref != gpu::HIT_NONE) : ours[i].prim == ref) ++ours_right;
  }
  r["per_rays"][set.name]["embree_differs"] = differ;
  r["per_rays"][set.name]["embree_differs_ours_right"] = ours_right;
}

// --- vkrt builders: build timing, then the same traversal kernel ------------
json bench_builder(Context& context, TracePass& tracer, const Scene& scene, BuilderKind kind,
                   const std::vector<RaySet>& sets, uint32_t reps, double sweep_cost,
                   const std::vector<std::vector<Hit>>& second) {
  json r = base_record(scene, builder_name(kind), is_gpu_builder(kind) ? "gpu" : "cpu", context);
  try {
    BuildMeasurement m = measure_build(context, scene, kind, reps, true);
    const bool gpu = is_gpu_builder(kind);
    set_build(r, gpu ? m.gpu_ms : m.host_ms);
    r["gpu_timestamps"] = gpu;
    r["host_ms"] = m.host_ms.median;
    r["host_ms_min"] = m.host_ms.min;
    r["host_ms_max"] = m.host_ms.max;
    r["passes"] = m.passes;
    r["bytes"] = m.metrics.bytes;
    r["nodes"] = m.metrics.nodes;
    r["depth"] = m.metrics.max_depth;
    r["sah_cost"] = m.metrics.sah_cost;
    r["sah_ratio"] = sweep_cost > 0 ? m.metrics.sah_cost / sweep_cost : 0.0;
    for (size_t k = 0; k < sets.size(); ++k) {
      TraceResult t = tracer.trace(m.last->gpu, *sets[k].rays, sets[k].any_hit);
      add_trace(r, scene, sets[k], t.hits, t.gpu_ms, t.nodes_per_ray(), t.tris_per_ray());
      if (k < second.size()) add_second_reference(r, sets[k], t.hits, second[k]);
    }
  } catch (const Error& e) {  // e.g. a GPU buffer limit: record it and go on
    r["skipped"] = e.what();
  }
  return r;
}

// --- Embree: LOW / MEDIUM / HIGH on 1 and 2 threads --------------------------
void bench_embree(std::vector<json>& out, const Context& context, const Scene& scene,
                  const std::vector<RaySet>& sets, uint32_t reps) {
#ifdef VKRT_HAVE_EMBREE
  const std::string version = embree_version();
  for (EmbreeQuality q : {EmbreeQuality::Low, EmbreeQuality::Medium, EmbreeQuality::High}) {
    for (int threads : {1, 2}) {
      json r = base_record(scene, std::string("embree-") + embree_quality_name(q), "reference", context);
      r["threads"] = threads;
      r["version"] = version;
      r["gpu_timestamps"] = false;
      try {
        EmbreeReference embree(scene.positions, threads);
        std::vector<double> ms;
        for (uint32_t rep = 0; rep <= reps; ++rep) {
          double t = embree.build(q);
          if (rep > 0) ms.push_back(t);
        }
        set_build(r, summarize(ms));
        r["host_ms"] = r["build_ms"];
        for (const RaySet& set : sets) {
          double trace_ms = 0;
          std::vector<Hit> hits = embree.trace(*set.rays, set.any_hit, threads, &trace_ms);
          add_trace(r, scene, set, hits, trace_ms, std::nullopt, std::nullopt);
        }
      } catch (const Error& e) {
        r["skipped"] = e.what();
      }
      out.push_back(r);
      print_record(r);
    }
  }
#else
  (void)sets;
  (void)reps;
  json r = base_record(scene, "embree", "reference", context);
  r["skipped"] = "not built with Embree (Debian package libembree-dev)";
  out.push_back(r);
  print_record(r);
#endif
}

// --- The driver's acceleration structure: fast build, fast trace ------------
// Triangle indices in 30-bit Morton order of their centroids (as our LBVH).
std::vector<uint32_t> morton_order(std::span<const glm::vec3> positions) {
  const lbvh::SceneBounds bounds = lbvh::compute_bounds(positions, 30);
  std::vector<uint64_t> codes = lbvh::morton_codes(positions, bounds, 30);
  std::vector<uint32_t> order(codes.size());
  std::iota(order.begin(), order.end(), 0u);
  lbvh::sort_pairs(codes, order);
  return order;
}

// driver-as (PREFER_FAST_TRACE), driver-as-fast-build and driver-as-sorted
// (fast trace over the triangles pre-sorted in Morton order, the sort not
// timed: lavapipe's builder does not sort them itself). The fast-build one
// is not traced (lavapipe's ray query is slow).
void bench_driver(std::vector<json>& out, Context& context, const Scene& scene, const std::vector<RaySet>& sets,
                  uint32_t reps) {
  struct Variant {
    const char* name;
    bool fast_trace, sorted, traced;
  };
  for (const Variant v : {Variant{"driver-as", true, false, true}, Variant{"driver-as-fast-build", false, false, false},
                          Variant{"driver-as-sorted", true, true, true}}) {
    json r = base_record(scene, v.name, "reference", context);
    r["build_flags"] = v.fast_trace ? "PREFER_FAST_TRACE" : "PREFER_FAST_BUILD";
    if (auto why = driver_as_unavailable(context, scene.triangle_count())) {
      r["skipped"] = *why;
      out.push_back(r);
      print_record(r);
      continue;
    }
    try {
      std::vector<uint32_t> order;
      std::vector<glm::vec3> sorted;
      if (v.sorted) {
        order = morton_order(scene.positions);
        sorted.reserve(scene.positions.size());
        for (uint32_t p : order)
          for (int k = 0; k < 3; ++k) sorted.push_back(scene.positions[3 * size_t(p) + k]);
      }
      DriverAccelerationStructure as(context, v.sorted ? std::span<const glm::vec3>(sorted) : scene.positions,
                                     v.fast_trace);
      DriverAsTiming t = as.time_builds(int(reps));
      set_build(r, {t.gpu_ms, t.gpu_ms_min, t.gpu_ms_max});
      r["gpu_timestamps"] = true;
      r["host_ms"] = t.host_ms;
      r["bytes"] = t.as_bytes;
      r["scratch_bytes"] = t.scratch_bytes;
      if (v.traced)
        for (const RaySet& set : sets) {
          TraceResult tr = as.trace(*set.rays, set.any_hit);
          if (v.sorted)
            for (Hit& h : tr.hits)
              if (h.prim != gpu::HIT_NONE) h.prim = order[h.prim];
          add_trace(r, scene, set, tr.hits, tr.gpu_ms, std::nullopt, std::nullopt);
        }
    } catch (const Error& e) {
      r["skipped"] = e.what();
    }
    out.push_back(r);
    print_record(r);
  }
}

}  // namespace

int run_bench(int argc, char** argv) {
  Args args(argc, argv, 2, with_common_valued({"--builders", "--rays", "--reps", "--size", "--json"}),
            with_common_flags({}));
  if (args.positional().empty()) throw Error("bench needs at least one SCENE");
  const Options o = parse_options(args);
  ContextOptions copts = context_options(args);
  copts.ray_query = o.driver;
  Context context(copts);
  TracePass tracer(context);
  std::printf("device: %s (%s %s)\n", context.info().name.c_str(), context.info().driver_name.c_str(),
              context.info().driver_info.c_str());
#ifndef VKRT_HAVE_EMBREE
  if (o.embree) std::printf("embree: skipped (not built with Embree)\n");
#endif
  std::vector<json> records;
  for (const std::string& path : args.positional()) {
    Scene scene = load_scene_logged(path);
    Stopwatch watch;
    const BenchRays rays = make_bench_rays(scene, o.width, o.height);
    const std::vector<RaySet> sets = ray_sets(rays, o);
    const std::vector<std::vector<Hit>> second = o.embree ? second_reference(scene, sets) : decltype(second){};
    const double sweep_cost =
        compute_metrics(build_cpu_bvh(make_build_input(scene.positions), CpuBuilder::SahSweep)).sah_cost;
    std::printf("%s: %u triangles; rays primary %zu, shadow %zu, diffuse %zu (%ux%u; rays and reference %.0f ms)\n",
                scene.source.c_str(), scene.triangle_count(), rays.primary.size(), rays.shadow.size(),
                rays.diffuse.size(), o.width, o.height, watch.ms());
    for (BuilderKind kind : o.builders) {
      records.push_back(bench_builder(context, tracer, scene, kind, sets, o.reps, sweep_cost, second));
      print_record(records.back());
    }
    if (o.embree) bench_embree(records, context, scene, sets, o.reps);
    if (o.driver) bench_driver(records, context, scene, sets, o.reps);
  }
  for (json& r : records) {
    r["reps"] = o.reps;
    r["ray_size"] = std::to_string(o.width) + "x" + std::to_string(o.height);
  }
  if (auto path = args.value("--json")) {
    std::ofstream out(*path);
    if (!out) throw Error(*path + ": cannot create file");
    out << json(records).dump(1) << "\n";
  }
  return 0;
}

}  // namespace vkrt::cli
