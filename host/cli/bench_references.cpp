#include "cli/bench_references.hpp"

#include <cstdio>
#include <numeric>

#include "bvh/lbvh_reference.hpp"
#include "check.hpp"
#include "vk/vk_check.hpp"
#include "cli/common.hpp"
#include "gpu/driver_as_build.hpp"
#ifdef VKRT_HAVE_EMBREE
#include "ref/embree_reference.hpp"
#endif

namespace vkrt::cli {

using nlohmann::json;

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

// --- Embree: LOW / MEDIUM / HIGH on 1 and 2 threads, single rays and packets --
// Two records per quality and thread count, the same build figures in both:
// embree-Q traced with single rays, embree-Q-p8 with packets of 8.
void bench_embree(std::vector<json>& out, const Context& context, const Scene& scene,
                  const std::vector<RaySet>& sets, uint32_t reps) {
#ifdef VKRT_HAVE_EMBREE
  const std::string version = embree_version();
  for (EmbreeQuality q : {EmbreeQuality::Low, EmbreeQuality::Medium, EmbreeQuality::High}) {
    for (int threads : {1, 2}) {
      json r = base_record(scene, std::string("embree-") + embree_quality_name(q), "reference", context);
      say("embree-%s, %d thread%s: %u timed builds after a warm-up, then %zu ray sets %u times",
          embree_quality_name(q), threads, threads == 1 ? "" : "s", reps, sets.size(), reps);
      r["threads"] = threads;
      r["version"] = version;
      r["gpu_timestamps"] = false;
      r["api"] = embree_api_name(EmbreeApi::Single);
      json packets;
      try {
        EmbreeReference embree(scene.positions, threads);
        r["vertices"] = embree.vertex_count();
        r["native_packets"] = embree.native_packets();
        std::vector<double> ms;
        for (uint32_t rep = 0; rep <= reps; ++rep) {
          double t = embree.build(q);
          if (rep > 0) ms.push_back(t);
        }
        set_build(r, summarize(ms));
        r["host_ms"] = r["build_ms"];
        for (const RaySet& set : sets) {
          std::vector<double> trace_ms;
          std::vector<Hit> hits;
          for (uint32_t rep = 0; rep < reps; ++rep) {
            double ms = 0;
            hits = embree.trace(*set.rays, set.any_hit, threads, &ms);
            trace_ms.push_back(ms);
          }
          add_trace(r, scene, set, hits, trace_ms, std::nullopt, std::nullopt);
        }
        packets = r;
        packets["builder"] = std::string("embree-") + embree_quality_name(q) + "-p8";
        packets["api"] = embree_api_name(EmbreeApi::Packet8);
        packets["mrays"] = json::object();
        packets["per_rays"] = json::object();
        for (const char* k : {"false_miss", "false_hit", "wrong_prim", "edge_ambiguous"}) packets[k] = uint64_t(0);
        for (const RaySet& set : sets) {
          std::vector<double> trace_ms;
          std::vector<Hit> hits;
          for (uint32_t rep = 0; rep < reps; ++rep) {
            double ms = 0;
            hits = embree.trace(*set.rays, set.any_hit, threads, &ms, EmbreeApi::Packet8);
            trace_ms.push_back(ms);
          }
          add_trace(packets, scene, set, hits, trace_ms, std::nullopt, std::nullopt);
        }
      } catch (const Error& e) {
        r["skipped"] = e.what();
      }
      out.push_back(r);
      print_record(r);
      if (!packets.is_null()) {
        out.push_back(packets);
        print_record(packets);
      }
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
namespace {

// Triangle indices in 30-bit Morton order of their centroids (as our LBVH).
std::vector<uint32_t> morton_order(std::span<const glm::vec3> positions) {
  const lbvh::SceneBounds bounds = lbvh::compute_bounds(positions, 30);
  std::vector<uint64_t> codes = lbvh::morton_codes(positions, bounds, 30);
  std::vector<uint32_t> order(codes.size());
  std::iota(order.begin(), order.end(), 0u);
  lbvh::sort_pairs(codes, order);
  return order;
}

}  // namespace

// driver-as (PREFER_FAST_TRACE), driver-as-fast-build and driver-as-sorted
// (fast trace over the triangles pre-sorted in Morton order, the sort not
// timed: lavapipe's builder does not sort them itself). The fast-build one
// is not traced (lavapipe's ray query is slow).
void bench_driver(std::vector<json>& out, Context& context, const Scene& scene, const std::vector<RaySet>& sets,
                  uint32_t reps, bool slow_references) {
  size_t rays = 0;
  for (const RaySet& set : sets) rays += set.rays->size();
  const double estimate = SLOW_RAY_QUERY_SECONDS_PER_RAY_TRIANGLE * double(rays) * double(scene.triangle_count());
  const bool too_slow = context.info().type == "cpu" && estimate > SLOW_REFERENCE_LIMIT_SECONDS && !slow_references;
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
      if (!v.traced) {
        r["trace_skipped"] = "built for its build time only (its trace would take the fast-trace build's time or more)";
      } else if (too_slow) {
        char why[256];
        std::snprintf(why, sizeof why,
                      "ray query on a CPU device: about %.0f s (limit %.0f s); --slow-references traces it",
                      estimate, SLOW_REFERENCE_LIMIT_SECONDS);
        r["trace_skipped"] = why;
      } else {
        // The driver's ray query can be slow (lavapipe): a line per set, with
        // the time left from the rate so far.
        size_t total = 0, done = 0;
        for (const RaySet& set : sets) total += set.rays->size();
        Stopwatch traced;
        for (const RaySet& set : sets) {
          if (done == 0) say("%s: tracing %zu %s rays with the driver's ray query", v.name, set.rays->size(), set.name);
          else
            say("%s: tracing %zu %s rays (%.0f s so far, about %.0f s left)", v.name, set.rays->size(), set.name,
                traced.ms() / 1e3, traced.ms() / 1e3 * double(total - done) / double(done));
          done += set.rays->size();
          TraceResult tr = as.trace(*set.rays, set.any_hit);
          if (v.sorted)
            for (Hit& h : tr.hits)
              if (h.prim != gpu::HIT_NONE) h.prim = order[h.prim];
          add_trace(r, scene, set, tr.hits, {tr.gpu_ms}, std::nullopt, std::nullopt);  // once: it is slow
        }
      }
    } catch (const DeviceFault&) {  // the device, not this reference: the command ends (exit 4 or 6)
      throw;
    } catch (const Error& e) {
      r["skipped"] = e.what();
    }
    out.push_back(r);
    print_record(r);
  }
}

}  // namespace vkrt::cli
