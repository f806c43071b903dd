#include "cli/bench_records.hpp"

#include <cstdio>
#include <ctime>

namespace vkrt::cli {
namespace {

using nlohmann::json;

HitComparison agreement(const Scene& scene, const RaySet& set, const std::vector<Hit>& hits) {
  HitComparison cmp;
  for (size_t i = 0; i < hits.size(); ++i) {
    if (set.any_hit) compare_occlusion(scene.positions, (*set.rays)[i], hits[i], (*set.ref)[i], cmp);
    else compare_hit(scene.positions, (*set.rays)[i], hits[i], (*set.ref)[i], cmp);
  }
  return cmp;
}

}  // namespace

// The trace figures of one ray set, added to record r: mrays, per_rays, and
// the agreement totals (false_miss, false_hit, wrong_prim, edge_ambiguous).
void add_trace(json& r, const Scene& scene, const RaySet& set, const std::vector<Hit>& hits,
               const std::vector<double>& trace_ms, std::optional<double> nodes_per_ray,
               std::optional<double> tris_per_ray) {
  const HitComparison cmp = agreement(scene, set, hits);
  const Summary ms = summarize(trace_ms);
  auto rate = [&](double t) { return t > 0 ? double(set.rays->size()) / (t * 1e3) : 0.0; };
  const double mrays = rate(ms.median);
  r["mrays"][set.name] = mrays;
  json& p = r["per_rays"][set.name];
  p = {{"rays", set.rays->size()}, {"ms", ms.median}, {"ms_min", ms.min}, {"ms_max", ms.max},
       {"trace_reps", trace_ms.size()}, {"mrays", mrays}, {"mrays_min", rate(ms.max)}, {"mrays_max", rate(ms.min)},
       {"false_miss", cmp.false_miss}, {"false_hit", cmp.false_hit}, {"wrong_prim", cmp.wrong_prim},
       {"edge_ambiguous", cmp.edge_ambiguous}, {"ties", cmp.ties}};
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
  r["structure"] = nullptr;  // vkrt's: bvh (the builders) or the structure (bench --structures)
  r["layout"] = nullptr;  // vkrt's builders: the node layout traced (bvh2, bvh4, bvh8)
  r["access"] = nullptr;  // vkrt's builders: how the kernel read it (bindings, addresses)
  r["kernel"] = nullptr;  // vkrt's builders: the traversal kernel (ray, packet)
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

static std::string fmt(const json& v, const char* f = "%.2f") {
  if (v.is_null()) return "-";
  char b[32];
  std::snprintf(b, sizeof(b), f, v.get<double>());
  return b;
}

void print_record_header() {
  std::printf("  %-20s %9s %6s %7s %6s %8s %8s %8s %6s %6s %6s %14s\n", "builder", "build ms", "spread", "MiB",
              "SAH x", "primary", "shadow", "diffuse", "spread", "nodes", "tris", "miss/hit/prim");
  std::printf("  %-20s %9s %6s %7s %6s %26s %6s %6s %6s %14s\n", "", "(median)", "", "", "", "Mrays/s of each set",
              "", "/ray", "/ray", "vs reference");
  std::fflush(stdout);
}

void print_record(const json& r) {
  char name[64];
  const std::string layout = r.contains("layout") && r["layout"].is_string() ? r["layout"].get<std::string>() : "bvh2";
  const bool bindings = r.contains("access") && r["access"] == "bindings";
  const bool packets = r.contains("kernel") && r["kernel"] == "packet";
  std::snprintf(name, sizeof(name), "%s%s%s%s%s", r["builder"].get<std::string>().c_str(),
                layout == "bvh2" ? "" : ("/" + layout).c_str(), packets ? " p" : "", bindings ? " b" : "",
                r.contains("threads") ? (r["threads"].get<int>() == 1 ? " 1t" : " 2t") : "");
  if (r.contains("skipped")) {
    std::printf("  %-20s skipped: %s\n", name, r["skipped"].get<std::string>().c_str());
    return;
  }
  std::string spread = "-";
  if (r["build_ms"].is_number() && r["build_ms"].get<double>() > 0 && r["build_ms_min"].is_number()) {
    char b[16];
    std::snprintf(b, sizeof b, "%.0f%%",
                  100.0 * (r["build_ms_max"].get<double>() - r["build_ms_min"].get<double>()) / r["build_ms"].get<double>());
    spread = b;
  }
  auto set_mrays = [&](const char* set) { return r["mrays"].contains(set) ? fmt(r["mrays"][set]) : std::string("-"); };
  // The trace spread: the largest (slowest - fastest) / median over the sets.
  double trace_spread = -1;
  for (const auto& [set, p] : r["per_rays"].items())
    if (p.contains("ms_min") && p["ms"].get<double>() > 0)
      trace_spread = std::max(trace_spread, (p["ms_max"].get<double>() - p["ms_min"].get<double>()) / p["ms"].get<double>());
  char trace_spread_text[16] = "-";
  if (trace_spread >= 0) std::snprintf(trace_spread_text, sizeof trace_spread_text, "%.0f%%", 100.0 * trace_spread);
  char errors[48];
  std::snprintf(errors, sizeof errors, "%llu/%llu/%llu", (unsigned long long)r["false_miss"].get<uint64_t>(),
                (unsigned long long)r["false_hit"].get<uint64_t>(), (unsigned long long)r["wrong_prim"].get<uint64_t>());
  std::printf("  %-20s %9s %6s %7s %6s %8s %8s %8s %6s %6s %6s %14s\n", name, fmt(r["build_ms"]).c_str(),
              spread.c_str(), r["bytes"].is_null() ? "-" : fmt(json(r["bytes"].get<double>() / (1 << 20))).c_str(),
              fmt(r["sah_ratio"], "%.3f").c_str(), set_mrays("primary").c_str(), set_mrays("shadow").c_str(),
              set_mrays("diffuse").c_str(), trace_spread_text, fmt(r["nodes_per_ray"], "%.1f").c_str(),
              fmt(r["tris_per_ray"], "%.1f").c_str(), errors);
  uint64_t differ = 0, ours_right = 0;
  for (const auto& [set, p] : r["per_rays"].items()) {
    differ += p.value("embree_differs", uint64_t(0));
    ours_right += p.value("embree_differs_ours_right", uint64_t(0));
  }
  if (differ)
    std::printf("  %-20s vs Embree: %llu rays differ, the reference sides with us on %llu\n", "",
                (unsigned long long)differ, (unsigned long long)ours_right);
  // The sets beyond the table's three columns, on a line of their own.
  std::string more;
  for (const char* set : {"closeup", "ao", "random"})
    if (r["mrays"].contains(set)) more += std::string(more.empty() ? "" : ", ") + set + " " + set_mrays(set);
  if (r.contains("render_frame"))
    more += std::string(more.empty() ? "" : ", ") + "a render frame " + fmt(r["render_frame"]["mrays"]);
  if (!more.empty()) std::printf("  %-20s Mrays/s: %s\n", "", more.c_str());
  if (r.contains("trace_skipped")) std::printf("  %-20s trace skipped: %s\n", "", r["trace_skipped"].get<std::string>().c_str());
  std::fflush(stdout);
}

}  // namespace vkrt::cli
