// The records of `vkrt bench` (docs/formats.md): the ray sets of a scene,
// the fields every record has, trace figures with per-ray agreement, and the
// line printed per record.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ref/brute_force.hpp"
#include "scene/scene.hpp"
#include "util/summary.hpp"
#include "vk/context.hpp"

namespace vkrt::cli {

// One ray set of a scene: its rays, reference hits and query kind.
struct RaySet {
  const char* name;
  const std::vector<Ray>* rays;
  const std::vector<RefHit>* ref;
  bool any_hit;
};

// scene, triangles, builder, kind, device, date, load, and every figure null.
nlohmann::json base_record(const Scene& scene, const std::string& builder, const std::string& kind,
                           const Context& context);
// build_ms, build_ms_min, build_ms_max.
void set_build(nlohmann::json& r, const Summary& ms);
// The trace figures of one ray set: mrays, per_rays and the agreement totals
// (false_miss, false_hit, wrong_prim, edge_ambiguous) against the reference.
// trace_ms: the GPU (or host) time of each repetition of the trace.
// `deviation`: two levels' (compare_hit's world_error); none for one level.
void add_trace(nlohmann::json& r, const Scene& scene, const RaySet& set, const std::vector<Hit>& hits,
               const std::vector<double>& trace_ms,
               std::optional<double> nodes_per_ray, std::optional<double> tris_per_ray,
               const TwoLevelDeviation& deviation = {});
// The table's header line, then one row per record (within 100 columns:
// build time and its spread, size, SAH ratio, Mrays/s of the primary,
// shadow and diffuse sets and their largest spread, rays whose hit differs
// from the CPU reference; "-" where a figure does not apply, with the
// reason in the summary; the JSON holds every figure).
void print_record_header();
void print_record(const nlohmann::json& r);
// After a scene's rows: the fastest build, the fastest trace (the geometric
// mean of the three sets' Mrays/s) and its ratio to Embree's, Embree's
// disagreement with the reference once (per group of rows when they
// differ), why columns are empty, and warnings when a row's repetitions
// spread more than 10% or the load average exceeded half the cores.
void print_bench_summary(const std::vector<nlohmann::json>& records, size_t first, uint32_t cores);
// The host's CPU ("model name" of /proc/cpuinfo), "" when unknown: a CPU
// driver's figures are the CPU's.
std::string host_cpu_model();

}  // namespace vkrt::cli
