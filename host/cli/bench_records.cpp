#include "cli/bench_records.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <sstream>

namespace vkrt::cli {
namespace {

using nlohmann::json;

HitComparison agreement(const Scene& scene, const RaySet& set, const std::vector<Hit>& hits,
                        const TwoLevelDeviation& deviation) {
  HitComparison cmp;
  for (size_t i = 0; i < hits.size(); ++i) {
    const Ray& ray = (*set.rays)[i];
    if (set.any_hit) compare_occlusion(scene.positions, ray, hits[i], (*set.ref)[i], cmp, deviation.at(ray));
    else compare_hit(scene.positions, ray, hits[i], (*set.ref)[i], cmp, deviation.at(ray));
  }
  return cmp;
}

}  // namespace

// The trace figures of one ray set, added to record r: mrays, per_rays, and
// the agreement totals (false_miss, false_hit, wrong_prim, edge_ambiguous).
void add_trace(json& r, const Scene& scene, const RaySet& set, const std::vector<Hit>& hits,
               const std::vector<double>& trace_ms, std::optional<double> nodes_per_ray,
               std::optional<double> tris_per_ray, const TwoLevelDeviation& deviation) {
  const HitComparison cmp = agreement(scene, set, hits, deviation);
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
            {"load", load}, {"host_cpu", host_cpu_model()}};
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

namespace {

constexpr double NOISY_SPREAD = 0.10;  // (slowest - fastest) / median beyond this: the ranking may be noise
constexpr const char* TRACE_SETS[] = {"primary", "shadow", "diffuse"};  // the table's columns

std::string row_name(const json& r) {
  const std::string layout = r.contains("layout") && r["layout"].is_string() ? r["layout"].get<std::string>() : "bvh2";
  const bool bindings = r.contains("access") && r["access"] == "bindings";
  const bool packets = r.contains("kernel") && r["kernel"] == "packet";
  std::string name = r["builder"].get<std::string>() + (layout == "bvh2" ? "" : "/" + layout) + (packets ? " p" : "") +
                     (bindings ? " b" : "");
  if (r.contains("threads")) name += r["threads"].get<int>() == 1 ? " 1t" : " 2t";
  if (r.value("instances_mode", "") == "two-level") name += " 2L";
  return name;
}

// (slowest - fastest) / median of the builds; -1 without repetitions.
double build_spread(const json& r) {
  if (!r["build_ms"].is_number() || !(r["build_ms"].get<double>() > 0) || !r["build_ms_min"].is_number()) return -1;
  return (r["build_ms_max"].get<double>() - r["build_ms_min"].get<double>()) / r["build_ms"].get<double>();
}

// The largest such spread over the ray sets' traces; -1 without.
double trace_spread(const json& r) {
  double worst = -1;
  for (const auto& [set, p] : r["per_rays"].items())
    if (p.contains("ms_min") && p["ms"].get<double>() > 0)
      worst = std::max(worst, (p["ms_max"].get<double>() - p["ms_min"].get<double>()) / p["ms"].get<double>());
  return worst;
}

std::string percent(double x) {
  if (x < 0) return "-";
  char b[16];
  std::snprintf(b, sizeof b, "%.0f%%", 100.0 * x);
  return b;
}

// The geometric mean of the table's ray sets' Mrays/s (every one present), or 0.
double trace_score(const json& r) {
  double log_sum = 0;
  int n = 0;
  for (const char* set : TRACE_SETS) {
    if (!r["mrays"].contains(set) || !r["mrays"][set].is_number() || !(r["mrays"][set].get<double>() > 0)) return 0;
    log_sum += std::log(r["mrays"][set].get<double>());
    ++n;
  }
  return n ? std::exp(log_sum / n) : 0;
}

uint64_t wrong_rays(const json& r) {
  return r["false_miss"].get<uint64_t>() + r["false_hit"].get<uint64_t>() + r["wrong_prim"].get<uint64_t>();
}

std::pair<uint64_t, uint64_t> embree_disagreement(const json& r) {
  uint64_t differ = 0, ours_right = 0;
  for (const auto& [set, p] : r["per_rays"].items()) {
    differ += p.value("embree_differs", uint64_t(0));
    ours_right += p.value("embree_differs_ours_right", uint64_t(0));
  }
  return {differ, ours_right};
}

// `text` in lines of at most 100 characters, the later ones indented.
void print_wrapped(const std::string& text) {
  constexpr size_t WIDTH = 100;
  std::string line, word;
  std::istringstream words(text);
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > WIDTH) {
      std::printf("%s\n", line.c_str());
      line = "   ";
    }
    line += (line.empty() || line == "   " ? "" : " ") + word;
  }
  if (!line.empty()) std::printf("%s\n", line.c_str());
}

}  // namespace

namespace {

std::string read_host_cpu_model() {
  std::FILE* f = std::fopen("/proc/cpuinfo", "r");
  if (!f) return "";
  char line[512];
  std::string model;
  while (std::fgets(line, sizeof line, f)) {
    if (std::strncmp(line, "model name", 10) != 0) continue;
    const char* colon = std::strchr(line, ':');
    if (!colon) continue;
    model = colon + 1;
    while (!model.empty() && (model.front() == ' ' || model.front() == '\t')) model.erase(model.begin());
    while (!model.empty() && (model.back() == '\n' || model.back() == ' ')) model.pop_back();
    break;
  }
  std::fclose(f);
  return model;
}

}  // namespace

std::string host_cpu_model() {
  static const std::string model = read_host_cpu_model();  // read once: every record carries it
  return model;
}

void print_record_header() {
  std::printf("  %-18s %8s %4s %6s %6s %8s %8s %8s %4s %6s\n", "builder/layout", "build ms", "+-", "MiB", "SAH x",
              "primary", "shadow", "diffuse", "+-", "wrong");
  std::fflush(stdout);
}

void print_record(const json& r) {
  const std::string name = row_name(r);
  if (r.contains("skipped")) {
    std::printf("  %-18s skipped: %s\n", name.c_str(), r["skipped"].get<std::string>().c_str());
    std::fflush(stdout);
    return;
  }
  auto set_mrays = [&](const char* set) { return r["mrays"].contains(set) ? fmt(r["mrays"][set]) : std::string("-"); };
  const bool traced = !r["per_rays"].empty();
  std::printf("  %-18s %8s %4s %6s %6s %8s %8s %8s %4s %6s\n", name.c_str(), fmt(r["build_ms"]).c_str(),
              percent(build_spread(r)).c_str(),
              r["bytes"].is_null() ? "-" : fmt(json(r["bytes"].get<double>() / (1 << 20))).c_str(),
              fmt(r["sah_ratio"], "%.3f").c_str(), set_mrays("primary").c_str(), set_mrays("shadow").c_str(),
              set_mrays("diffuse").c_str(), percent(trace_spread(r)).c_str(),
              traced ? std::to_string(wrong_rays(r)).c_str() : "-");
  std::fflush(stdout);
}

void print_bench_summary(const std::vector<json>& records, size_t first, uint32_t cores) {
  const json* fastest_build = nullptr;
  const json* fastest_trace = nullptr;
  const json* embree = nullptr;
  std::vector<std::string> notes;
  std::map<std::pair<uint64_t, uint64_t>, std::vector<std::string>> disagreements;
  double worst_spread = -1, load = 0;
  std::string worst_row;
  size_t noisy = 0;
  for (size_t i = first; i < records.size(); ++i) {
    const json& r = records[i];
    load = std::max(load, r.value("load", 0.0));
    if (r.contains("skipped")) continue;
    const bool ours = r["kind"] != "reference";
    if (r.contains("trace_skipped"))
      notes.push_back(row_name(r) + ": no trace columns: " + r["trace_skipped"].get<std::string>());
    if (ours && r["build_ms"].is_number() &&
        (!fastest_build || r["build_ms"].get<double>() < (*fastest_build)["build_ms"].get<double>()))
      fastest_build = &r;
    const double score = trace_score(r);
    if (ours && score > 0 && (!fastest_trace || score > trace_score(*fastest_trace))) fastest_trace = &r;
    if (!ours && r["builder"].get<std::string>().rfind("embree", 0) == 0 && score > 0 &&
        (!embree || score > trace_score(*embree)))
      embree = &r;  // Embree's fastest row
    if (ours && !r["per_rays"].empty()) disagreements[embree_disagreement(r)].push_back(row_name(r));
    const double spread = std::max(build_spread(r), trace_spread(r));
    if (spread > NOISY_SPREAD) {
      ++noisy;
      if (spread > worst_spread) {
        worst_spread = spread;
        worst_row = row_name(r);
      }
    }
  }
  char text[512];
  if (fastest_build) {
    std::snprintf(text, sizeof text, "fastest build: %s, %.2f ms", row_name(*fastest_build).c_str(),
                  (*fastest_build)["build_ms"].get<double>());
    print_wrapped(text);
  }
  if (fastest_trace) {
    std::snprintf(text, sizeof text, "fastest trace: %s, %.2f Mrays/s (geometric mean of primary, shadow, diffuse)",
                  row_name(*fastest_trace).c_str(), trace_score(*fastest_trace));
    std::string line = text;
    if (embree) {
      std::snprintf(text, sizeof text, "; vkrt best / Embree (%s): %.2fx", row_name(*embree).c_str(),
                    trace_score(*fastest_trace) / trace_score(*embree));
      line += text;
    }
    print_wrapped(line);
  }
  // Embree's disagreement with the reference is Embree's: said once, unless rows differ.
  for (const auto& [d, rows] : disagreements) {
    if (d.first == 0) continue;
    std::snprintf(text, sizeof text, "vs Embree: %llu rays differ, the reference sides with vkrt on %llu",
                  (unsigned long long)d.first, (unsigned long long)d.second);
    std::string which = disagreements.size() == 1 ? " (every row)" : " (" + std::to_string(rows.size()) + " rows: ";
    if (disagreements.size() > 1)
      for (size_t k = 0; k < rows.size(); ++k) which += (k ? ", " : "") + rows[k] + (k + 1 == rows.size() ? ")" : "");
    print_wrapped(text + which);
  }
  for (const std::string& n : notes) print_wrapped("note: " + n);
  if (noisy > 0) {
    std::snprintf(text, sizeof text,
                  "warning: %zu rows spread more than %.0f%% over their repetitions (worst %s, %.0f%%): the ranking may "
                  "be noise; rerun with more --reps on an idle machine",
                  noisy, 100 * NOISY_SPREAD, worst_row.c_str(), 100 * worst_spread);
    print_wrapped(text);
  }
  if (cores > 0 && load > 0.5 * double(cores)) {
    std::snprintf(text, sizeof text,
                  "warning: the load average was %.2f on %u cores while measuring: other work shares the machine",
                  load, cores);
    print_wrapped(text);
  }
  std::fflush(stdout);
}

}  // namespace vkrt::cli
