// `vkrt bench --structures`: the acceleration structures other than the
// BVH (accel/accel.hpp) on the same rays as the BVH builders: build
// time (where it runs), memory, references per triangle, Mrays/s of each
// ray set, cells or nodes and triangles visited per ray, and agreement
// with the double-precision reference ray by ray (docs/structures.md).
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/bench_records.hpp"
#include "gpu/build_structure.hpp"
#include "gpu/trace_pass.hpp"

namespace vkrt::cli {

// The brute force traces at most this many ray-triangle tests per ray set:
// a prefix of each set (at least 256 rays), said in the record
// (per_rays.SET.rays and rays_of_set).
inline constexpr double BRUTE_FORCE_TEST_LIMIT = 2e8;

// One record: `reps` timed builds after a warm-up, then each set traced
// `reps` times. A structure whose build or trace fails (a device limit) is
// recorded with the reason in `skipped` or `trace_skipped`.
nlohmann::json bench_structure(Context& context, TracePass& tracer, const Scene& scene, Accel kind,
                               const StructureOptions& options, const std::vector<RaySet>& sets, uint32_t reps,
                               TraceAccess access);

}  // namespace vkrt::cli
