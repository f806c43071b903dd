// Tracing helpers for tests: run the GPU trace and compare every ray with
// the double-precision reference.
#pragma once
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/build_bvh.hpp"
#include "gpu/trace_pass.hpp"
#include "ref/brute_force.hpp"

namespace vkrt::test {

// Traces `rays` on the GPU (closest hit, and any hit) and expects zero false
// misses, false hits and wrong primitives against the reference, no stack
// overflow, and any-hit hitting exactly where the reference hits.
HitComparison expect_exact_trace(std::span<const glm::vec3> positions, const GpuBvh& bvh,
                                 std::span<const Ray> rays);

// Builds with `builder` and runs expect_exact_trace.
HitComparison expect_exact_trace(std::span<const glm::vec3> positions, std::span<const Ray> rays,
                                 BuilderKind builder);

}  // namespace vkrt::test
