// The driver's own acceleration structure build (host/gpu/driver_as_build.hpp),
// the reference `vkrt bench` compares our builders with: it runs where
// the device has VK_KHR_acceleration_structure + VK_KHR_ray_query (lavapipe
// of Mesa 25), gives positive times and sizes, traces by ray query in agreement
// with the double-precision reference, and is validation-clean.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gpu/driver_as_build.hpp"
#include "ref/brute_force.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

// A context of its own: test::context() is created without ray query.
std::unique_ptr<Context> ray_query_context() {
  ContextOptions options;
  options.validation = true;
  options.ray_query = true;
  auto context = std::make_unique<Context>(options);
  EXPECT_TRUE(context->instance().validation()) << "the validation layers are not on";
  return context;
}

std::string validation_report(Context& context) {
  std::string report;
  for (const auto& m : context.instance().take_validation_messages()) report += "\n  " + m;
  return report;
}

#define SKIP_WITHOUT_RAY_QUERY(context)                                                             \
  if (!(context).ray_query_enabled())                                                               \
  GTEST_SKIP() << "ray query not supported by " << (context).info().name << " ("                    \
               << (context).info().driver_info << ", older Mesa): driver comparison skipped"

TEST(DriverAs, BuildsRandomTrianglesWithPositiveTimesAndSizes) {
  auto context = ray_query_context();
  SKIP_WITHOUT_RAY_QUERY(*context);
  auto positions = test::random_triangles(10000, 7);
  for (bool fast_trace : {false, true}) {
    SCOPED_TRACE(fast_trace ? "prefer fast trace" : "prefer fast build");
    std::string why;
    auto timing = time_driver_as_build(*context, positions, fast_trace, 3, &why);
    ASSERT_TRUE(timing.has_value()) << why;
    if (context->info().timestamp_valid_bits) {
      EXPECT_GT(timing->gpu_ms, 0.0);
      EXPECT_LE(timing->gpu_ms_min, timing->gpu_ms);
      EXPECT_GE(timing->gpu_ms_max, timing->gpu_ms);
    }
    EXPECT_GT(timing->host_ms, 0.0);
    EXPECT_GT(timing->as_bytes, 0u);
    EXPECT_GT(timing->scratch_bytes, 0u);
  }
  EXPECT_EQ(validation_report(*context), "");
}

// The ray-query trace on the driver's structure: closest hits agree with the
// double-precision reference ray by ray, any-hit says occluded exactly when
// the reference does (edges aside), and the run is validation-clean.
TEST(DriverAs, RayQueryTraceAgreesWithReference) {
  auto context = ray_query_context();
  SKIP_WITHOUT_RAY_QUERY(*context);
  auto positions = test::random_triangles(3000, 11);
  const Bounds bounds = test::bounds_of(positions);
  std::vector<Ray> rays = test::camera_rays(bounds, 48, 40);
  for (const Ray& r : test::random_rays(bounds, 2000, 5)) rays.push_back(r);
  const std::vector<RefHit> ref = trace_reference_bvh(positions, rays);
  for (bool fast_trace : {false, true}) {
    DriverAccelerationStructure as(*context, positions, fast_trace);
    for (bool any_hit : {false, true}) {
      SCOPED_TRACE(std::string(fast_trace ? "fast trace" : "fast build") + (any_hit ? ", any hit" : ", closest"));
      TraceResult result = as.trace(rays, any_hit);
      ASSERT_EQ(result.hits.size(), rays.size());
      HitComparison cmp;
      for (size_t i = 0; i < rays.size(); ++i) {
        if (any_hit) compare_occlusion(positions, rays[i], result.hits[i], ref[i], cmp);
        else compare_hit(positions, rays[i], result.hits[i], ref[i], cmp);
      }
      EXPECT_TRUE(cmp.exact()) << cmp.summary();
      EXPECT_GT(cmp.agree, rays.size() / 2) << cmp.summary();
    }
  }
  EXPECT_EQ(validation_report(*context), "");
}

TEST(DriverAs, SingleTriangleIsValidationClean) {
  auto context = ray_query_context();
  SKIP_WITHOUT_RAY_QUERY(*context);
  auto positions = test::random_triangles(1, 3);
  std::string why;
  auto timing = time_driver_as_build(*context, positions, false, 1, &why);
  ASSERT_TRUE(timing.has_value()) << why;
  EXPECT_GT(timing->as_bytes, 0u);
  EXPECT_EQ(validation_report(*context), "");
}

TEST(DriverAs, NoTrianglesIsUnavailableWithAReason) {
  auto context = ray_query_context();
  SKIP_WITHOUT_RAY_QUERY(*context);
  std::string why;
  EXPECT_FALSE(time_driver_as_build(*context, {}, true, 1, &why).has_value());
  EXPECT_NE(why.find("no triangles"), std::string::npos) << why;
  EXPECT_EQ(validation_report(*context), "");
}

TEST(DriverAs, ContextWithoutRayQueryOptionIsUnavailableWithAReason) {
  Context& context = test::context();  // created without ContextOptions::ray_query
  ASSERT_FALSE(context.ray_query_enabled());
  std::string why;
  auto positions = test::random_triangles(10, 1);
  EXPECT_FALSE(time_driver_as_build(context, positions, false, 1, &why).has_value());
  EXPECT_NE(why.find("not enabled"), std::string::npos) << why;
}

}  // namespace
}  // namespace vkrt
