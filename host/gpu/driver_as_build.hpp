// The Vulkan driver's own bottom-level acceleration structure build
// (VK_KHR_acceleration_structure) on the same triangles as our BVH builders,
// timed for comparison: GPU timestamps around vkCmdBuildAccelerationStructuresKHR
// only, and the host wall time of the submission (record, submit, wait), as
// BuiltBvh::host_ms is for the LBVH. Needs a Context created with
// ContextOptions::ray_query (Context::ray_query_enabled()).
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include <glm/glm.hpp>

#include "gpu/trace_pass.hpp"
#include "vk/context.hpp"

namespace vkrt {

struct DriverAsTiming {
  double gpu_ms = 0;      // median over the timed builds (0 when the queue has no timestamps)
  double gpu_ms_min = 0;
  double gpu_ms_max = 0;
  double host_ms = 0;     // median wall time of submit_and_wait around the build
  uint64_t as_bytes = 0;       // accelerationStructureSize
  uint64_t scratch_bytes = 0;  // buildScratchSize
};

// Builds a BLAS of the triangles (`positions`: 3 per triangle, float3, no
// index buffer, opaque) once as a warm-up and then `reps` times (at least 1),
// with PREFER_FAST_TRACE or PREFER_FAST_BUILD. Returns nullopt, with the
// reason in *why_unavailable (if given), when the context has no ray query /
// acceleration structures or there are no triangles. Throws vkrt::Error on
// Vulkan failures.
// Why the driver cannot build `triangles` here (no ray query enabled, none, or
// more than maxPrimitiveCount), or nullopt when it can.
std::optional<std::string> driver_as_unavailable(Context& context, size_t triangles);

// The driver's BLAS over the triangles (as above), kept, plus for trace() a
// TLAS of one instance (identity, no face culling) and the ray-query trace
// pass (shaders/trace_ray_query.comp). Throws vkrt::Error with the reason of
// driver_as_unavailable().
class DriverAccelerationStructure {
 public:
  DriverAccelerationStructure(Context& context, std::span<const glm::vec3> positions, bool prefer_fast_trace);
  ~DriverAccelerationStructure();
  DriverAccelerationStructure(const DriverAccelerationStructure&) = delete;
  DriverAccelerationStructure& operator=(const DriverAccelerationStructure&) = delete;

  // One warm-up and `reps` timed builds of the BLAS (the last one is kept).
  DriverAsTiming time_builds(int reps);
  // Closest hit (or any hit) of every ray by ray query; builds the BLAS (once,
  // if not yet) and the TLAS. gpu_ms: timestamps around the dispatch; no
  // traversal counters (stats stay zero).
  TraceResult trace(std::span<const Ray> rays, bool any_hit);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

std::optional<DriverAsTiming> time_driver_as_build(Context& context, std::span<const glm::vec3> positions,
                                                   bool prefer_fast_trace, int reps,
                                                   std::string* why_unavailable = nullptr);

}  // namespace vkrt
