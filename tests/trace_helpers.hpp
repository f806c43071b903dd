// Tracing helpers for tests: run the GPU trace and compare every ray with
// the double-precision reference.
#pragma once
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/build_bvh.hpp"
#include "gpu/trace_pass.hpp"
#include "ref/brute_force.hpp"

namespace vkrt::test {

// A builder and the layout its BVH is traced in.
struct BvhConfig {
  BuilderKind builder;
  Accel layout;
  std::string name() const { return builder_name(builder) + "/" + accel_name(layout); }
};
std::vector<BvhConfig> all_bvh_configs();  // every builder in every layout
// build_bvh, then encode_layout.
BuiltBvh build_config(const Scene& scene, BvhConfig config);

// Traces `rays` on the GPU (closest hit, and any hit) and expects zero false
// misses, false hits and wrong primitives against the reference, no stack
// overflow, any-hit hitting exactly where the reference hits, and (where
// the device has device addresses) the same hits through bindings and
// through addresses, and (binary layout) the packet kernel exact against
// the reference too.
// `deviation`: two levels' (compare_hit's world_error); none for one level.
HitComparison expect_exact_trace(std::span<const glm::vec3> positions, const GpuAccel& bvh,
                                 std::span<const Ray> rays, const TwoLevelDeviation& deviation = {});
// The same against `reference`, the reference's hits of these rays on these
// triangles (trace_reference_bvh), computed once by a caller that checks
// several structures over one scene: the reference (a double-precision BVH
// built and walked on the host) is most of such a test's time.
HitComparison expect_exact_trace(std::span<const glm::vec3> positions, const GpuAccel& bvh,
                                 std::span<const Ray> rays, const std::vector<RefHit>& reference,
                                 const TwoLevelDeviation& deviation = {});

// Builds with `builder` and runs expect_exact_trace on its BVH in every
// layout (bvh2, and bvh4 and bvh8 encoded from it, each validated first);
// returns the binary layout's comparison.
HitComparison expect_exact_trace(std::span<const glm::vec3> positions, std::span<const Ray> rays,
                                 BuilderKind builder);
// The same against the reference's hits of these rays (computed once for several builders).
HitComparison expect_exact_trace(std::span<const glm::vec3> positions, std::span<const Ray> rays,
                                 BuilderKind builder, const std::vector<RefHit>& reference);

}  // namespace vkrt::test
