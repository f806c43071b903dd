// The references of `vkrt bench` a user would pick instead of vkrt: Embree 3
// (when built with it) and the Vulkan driver's acceleration structures, on
// the same rays, with their agreement (docs/commands.md).
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/bench_records.hpp"

namespace vkrt::cli {

// Embree MEDIUM's hits on 2 threads, per ray set: a second, independent
// reference (empty without Embree).
std::vector<std::vector<Hit>> second_reference(const Scene& scene, const std::vector<RaySet>& sets);

// embree-low/medium/high on 1 and 2 threads: build times, trace, agreement
// (one skipped record without Embree). Appends and prints the records.
void bench_embree(std::vector<nlohmann::json>& out, const Context& context, const Scene& scene,
                  const std::vector<RaySet>& sets, uint32_t reps);

// driver-as, driver-as-fast-build, driver-as-sorted (skipped with the reason
// where the device lacks ray query). Appends and prints the records. On a
// CPU device (lavapipe) the ray query's trace is left out, with the reason
// in trace_skipped, when it would take more than about 20 s (estimate:
// SLOW_RAY_QUERY_SECONDS_PER_RAY_TRIANGLE x rays x triangles), unless
// slow_references.
inline constexpr double SLOW_RAY_QUERY_SECONDS_PER_RAY_TRIANGLE = 6.7e-10;  // lavapipe, bunny: 65 s
inline constexpr double SLOW_REFERENCE_LIMIT_SECONDS = 20.0;
void bench_driver(std::vector<nlohmann::json>& out, Context& context, const Scene& scene,
                  const std::vector<RaySet>& sets, uint32_t reps, bool slow_references);

}  // namespace vkrt::cli
