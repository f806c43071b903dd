// Build timing shared by `vkrt build-stats` and `vkrt bench`: one warm-up
// build and N timed builds of one builder on one scene.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bvh/metrics.hpp"
#include "gpu/build_bvh.hpp"
#include "util/summary.hpp"

namespace vkrt::cli {

// Comma-separated builder names (parse_builder); at least one.
std::vector<BuilderKind> parse_builder_list(const std::string& list);

struct BuildMeasurement {
  std::string scene, builder;
  uint32_t triangles = 0;
  Summary gpu_ms, host_ms;               // over the timed builds
  std::map<std::string, double> passes;  // median GPU ms per pass
  BvhMetrics metrics;                    // of the warm-up build
  double sah_ratio = 0;                  // set by the caller
  std::optional<BuiltBvh> last;          // the last build, when asked to keep it
};

// Builds once (warm-up, metrics) and then `reps` times; keeps the last build
// with keep_last. Throws what build_bvh throws (e.g. a GPU buffer limit).
BuildMeasurement measure_build(Context& context, const Scene& scene, BuilderKind kind, uint32_t reps,
                               bool keep_last = false);

}  // namespace vkrt::cli
