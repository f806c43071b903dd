#include "cli/bench_numerics.hpp"

#include <algorithm>
#include <cstdio>

#include "cli/bench_records.hpp"
#include "cli/build_measure.hpp"
#include "cli/common.hpp"
#include "gpu/intersect_tests.hpp"
#include "gpu/trace_pass.hpp"
#include "ref/numerics_cases.hpp"
#include "render/bench_rays.hpp"
#include "scene/load_scene.hpp"
#include "util/summary.hpp"

namespace vkrt::cli {
namespace {

using nlohmann::json;

// One case: a scene, its closest-hit rays and their reference hits.
struct Case {
  std::string name, description;
  Scene scene;
  std::vector<Ray> rays;
  std::vector<RefHit> ref;
  std::vector<uint8_t> must_hit;  // NumericsCase::must_hit; a scene's rays: none
};

Case hard_case(NumericsCase c) {
  Case out{c.name, c.description, {}, std::move(c.rays), {}, std::move(c.must_hit)};
  out.scene.positions = std::move(c.positions);
  out.scene.material_ids.assign(out.scene.positions.size() / 3, 0);
  out.scene.source = "hard:" + c.name;
  return out;
}

Case scene_case(const std::string& spec, const NumericsOptions& o) {
  Case c{spec, "", load_scene(spec, o.load), {}, {}, {}};
  c.name = c.scene.source;
  BenchRays rays = make_bench_rays(c.scene, o.width, o.height);
  c.rays = std::move(rays.primary);
  c.rays.insert(c.rays.end(), rays.diffuse.begin(), rays.diffuse.end());
  c.ref = std::move(rays.primary_ref);
  c.ref.insert(c.ref.end(), rays.diffuse_ref.begin(), rays.diffuse_ref.end());
  c.must_hit.assign(c.rays.size(), 0);
  c.description = "the bench's primary and diffuse rays of a " + std::to_string(o.width) + "x" +
                  std::to_string(o.height) + " camera";
  return c;
}

const IntersectTests VARIANTS[] = {{TriangleTest::Watertight, BoxTest::Robust},
                                   {TriangleTest::Watertight, BoxTest::Fast},
                                   {TriangleTest::Moller, BoxTest::Robust},
                                   {TriangleTest::Moller, BoxTest::Fast}};

double per_million(uint64_t count, size_t rays) { return rays ? 1e6 * double(count) / double(rays) : 0.0; }

json trace_variant(Context& context, TracePass& tracer, const Case& c, const BuildMeasurement& m, BuilderKind kind,
                   uint32_t reps) {
  std::vector<double> ms;
  TraceResult t;
  for (uint32_t rep = 0; rep <= reps; ++rep) {  // rep 0 is the warm-up (the pipeline is made on first use)
    t = tracer.trace(m.last->gpu, c.rays, false, default_access(context));
    if (rep > 0) ms.push_back(t.gpu_ms);
  }
  if (t.stats.stack_overflows) throw Error(c.name + ": rays overflowed the traversal stack");
  // A leak: a miss of a ray that must hit (through a closed surface), or
  // of a reference hit well inside its triangle (the bench's false miss).
  // An edge miss: any other miss of a reference hit (a silhouette graze).
  HitComparison cmp;
  uint64_t leaks = 0, edge_misses = 0;
  for (size_t i = 0; i < c.rays.size(); ++i) {
    const uint64_t false_misses = cmp.false_miss;
    compare_hit(c.scene.positions, c.rays[i], t.hits[i], c.ref[i], cmp);
    if (c.ref[i].prim == gpu::HIT_NONE || t.hits[i].prim != gpu::HIT_NONE) continue;
    const bool leak = c.must_hit[i] || cmp.false_miss != false_misses;
    (leak ? leaks : edge_misses)++;
  }
  const Summary s = summarize(ms);
  auto rate = [&](double v) { return v > 0 ? double(c.rays.size()) / (v * 1e3) : 0.0; };
  json r = base_record(c.scene, builder_name(kind), is_gpu_builder(kind) ? "gpu" : "cpu", context);
  r["mode"] = "numerics";
  r["case"] = c.name;
  r["description"] = c.description;
  r["rays"] = c.rays.size();
  r["tri_test"] = triangle_test_name(tracer.tests().triangle);
  r["box_test"] = box_test_name(tracer.tests().box);
  r["layout"] = "bvh2";
  r["access"] = access_name(default_access(context));
  r["kernel"] = "ray";
  set_build(r, is_gpu_builder(kind) ? m.gpu_ms : m.host_ms);
  r["sah_cost"] = m.metrics.sah_cost;
  r["nodes"] = m.metrics.nodes;
  r["depth"] = m.metrics.max_depth;
  r["trace_ms"] = s.median;
  r["trace_ms_min"] = s.min;
  r["trace_ms_max"] = s.max;
  r["mrays"] = rate(s.median);
  r["mrays_min"] = rate(s.max);
  r["mrays_max"] = rate(s.min);
  r["nodes_per_ray"] = t.nodes_per_ray();
  r["tris_per_ray"] = t.tris_per_ray();
  r["leaks"] = leaks;
  r["leaks_per_million"] = per_million(leaks, c.rays.size());
  r["must_hit"] = std::count(c.must_hit.begin(), c.must_hit.end(), uint8_t(1));
  r["edge_misses"] = edge_misses;
  r["false_miss"] = cmp.false_miss;
  r["false_hit"] = cmp.false_hit;
  r["wrong_prim"] = cmp.wrong_prim;
  r["edge_ambiguous"] = cmp.edge_ambiguous;
  r["ties"] = cmp.ties;
  r["exact"] = cmp.exact();
  return r;
}

void print_header() {
  std::printf("%-18s %-12s %-10s %-6s %9s %9s %8s %10s %7s %7s %7s %7s %8s\n", "case", "builder", "tri-test", "box",
              "build ms", "Mrays/s", "vs exact", "leaks/1M", "leaks", "edge m.", "f.hits", "wrong", "nodes/r");
}

void print_row(const json& r, double exact_mrays) {
  const double mrays = r["mrays"].get<double>();
  std::printf("%-18s %-12s %-10s %-6s %9.2f %9.2f %8.3f %10.1f %7llu %7llu %7llu %7llu %8.1f\n",
              r["case"].get<std::string>().substr(0, 18).c_str(), r["builder"].get<std::string>().c_str(),
              r["tri_test"].get<std::string>().c_str(), r["box_test"].get<std::string>().c_str(),
              r["build_ms"].get<double>(), mrays, exact_mrays > 0 ? mrays / exact_mrays : 0.0,
              r["leaks_per_million"].get<double>(), (unsigned long long)r["leaks"].get<uint64_t>(),
              (unsigned long long)r["edge_misses"].get<uint64_t>(), (unsigned long long)r["false_hit"].get<uint64_t>(), (unsigned long long)r["wrong_prim"].get<uint64_t>(),
              r["nodes_per_ray"].get<double>());
}

}  // namespace

std::vector<json> bench_numerics(Context& context, const NumericsOptions& o) {
  std::vector<std::unique_ptr<TracePass>> tracers;
  for (const IntersectTests& v : VARIANTS) tracers.push_back(std::make_unique<TracePass>(context, v));
  std::vector<Case> cases;
  const bool no_cases = o.cases.size() == 1 && o.cases[0] == "none";
  if (no_cases && o.scenes.empty()) throw Error("--numerics --cases none needs at least one SCENE");
  if (!no_cases) say("making the hard cases and their double-precision reference hits");
  std::vector<NumericsCase> all = no_cases ? std::vector<NumericsCase>{} : numerics_cases();
  for (const std::string& name : no_cases ? std::vector<std::string>{} : o.cases) {
    bool known = false;
    for (const NumericsCase& c : all) known |= c.name == name;
    if (!known) {
      std::string names;
      for (const NumericsCase& c : all) names += (names.empty() ? "" : ", ") + c.name;
      throw Error("--cases: unknown case '" + name + "' (known: " + names + ")");
    }
  }
  for (NumericsCase& c : all)
    if (o.cases.empty() || std::find(o.cases.begin(), o.cases.end(), c.name) != o.cases.end())
      cases.push_back(hard_case(std::move(c)));
  for (Case& c : cases) c.ref = trace_reference_bvh(c.scene.positions, c.rays);
  for (const std::string& spec : o.scenes) {
    say("%s: loading, making its bench rays and their reference hits", spec.c_str());
    cases.push_back(scene_case(spec, o));
  }
  std::vector<json> out;
  print_header();
  for (size_t ci = 0; ci < cases.size(); ++ci) {
    const Case& c = cases[ci];
    say("[%zu/%zu] %s: %u triangles, %zu rays (%s)", ci + 1, cases.size(), c.name.c_str(), c.scene.triangle_count(),
        c.rays.size(), c.description.c_str());
    for (BuilderKind kind : o.builders) {
      const BuildMeasurement m = measure_build(context, c.scene, kind, o.reps, true);
      double exact_mrays = 0;
      for (const auto& tracer : tracers) {
        json r = trace_variant(context, *tracer, c, m, kind, o.reps);
        if (tracer->tests().exact()) exact_mrays = r["mrays"].get<double>();
        r["mrays_vs_exact"] = exact_mrays > 0 ? r["mrays"].get<double>() / exact_mrays : 0.0;
        print_row(r, exact_mrays);
        out.push_back(std::move(r));
      }
    }
  }
  return out;
}

}  // namespace vkrt::cli
