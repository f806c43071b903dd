#include "cli/bench_structures.hpp"

#include <algorithm>

#include "cli/common.hpp"
#include "vk/vk_check.hpp"

namespace vkrt::cli {

using nlohmann::json;

namespace {

void set_stats(json& r, const StructureStats& s, uint32_t triangles) {
  r["built_on"] = s.built_on;
  r["bytes"] = s.bytes;
  r["bytes_per_triangle"] = triangles ? double(s.bytes) / triangles : 0.0;
  r["nodes"] = s.nodes;
  r["leaves"] = s.leaves;
  r["empty_leaves"] = s.empty_leaves;
  r["refs"] = s.refs;
  r["refs_per_triangle"] = s.refs_per_triangle(triangles);
  r["depth"] = s.depth;
  if (s.res != glm::uvec3(0u)) r["grid_res"] = {s.res.x, s.res.y, s.res.z};
}

}  // namespace

json bench_structure(Context& context, TracePass& tracer, const Scene& scene, Accel kind,
                     const StructureOptions& options, const std::vector<RaySet>& sets, uint32_t reps,
                     TraceAccess access) {
  json r = base_record(scene, accel_name(kind), "cpu", context);
  r["structure"] = accel_name(kind);
  r["access"] = access_name(access);
  r["kernel"] = "ray";
  if (kind == Accel::Grid) r["grid_lambda"] = options.grid_lambda;
  if (kind == Accel::Octree) r["octree_leaf"] = options.leaf_size, r["octree_depth"] = options.octree_depth;
  try {
    std::vector<double> ms;
    std::optional<BuiltStructure> built;
    for (uint32_t rep = 0; rep <= reps; ++rep) {  // rep 0 is the warm-up
      built.reset();
      built.emplace(build_structure(context, scene, kind, DEFAULT_BUILDER, options));
      if (rep > 0) ms.push_back(built->stats.build_ms);
    }
    set_build(r, summarize(ms));
    r["host_ms"] = r["build_ms"];
    set_stats(r, built->stats, scene.triangle_count());
    for (const RaySet& set : sets) {
      // The brute force: a prefix of the set where the whole would take too long.
      size_t count = set.rays->size();
      if (kind == Accel::None && scene.triangle_count() > 0)
        count = std::min(count, std::max<size_t>(256, size_t(BRUTE_FORCE_TEST_LIMIT / scene.triangle_count())));
      const std::vector<Ray> rays(set.rays->begin(), set.rays->begin() + count);
      const std::vector<RefHit> ref(set.ref->begin(), set.ref->begin() + count);
      const RaySet part{set.name, &rays, &ref, set.any_hit};
      std::vector<double> trace_ms;
      TraceResult t;
      tracer.trace(built->device(), rays, set.any_hit, access);  // warm-up: the pipeline
      for (uint32_t rep = 0; rep < reps; ++rep) {
        t = tracer.trace(built->device(), rays, set.any_hit, access);
        trace_ms.push_back(t.gpu_ms);
      }
      if (t.stats.stack_overflows)
        throw Error(std::to_string(t.stats.stack_overflows) + " " + set.name + " rays overflowed the traversal stack");
      add_trace(r, scene, part, t.hits, trace_ms, t.nodes_per_ray(), t.tris_per_ray());
      if (count < set.rays->size()) r["rays_of_set"][set.name] = set.rays->size();
    }
  } catch (const DeviceFault&) {  // the device, not this step: the command ends (exit 4 or 6)
    throw;
  } catch (const Error& e) {
    r["skipped"] = e.what();
  }
  return r;
}

}  // namespace vkrt::cli
