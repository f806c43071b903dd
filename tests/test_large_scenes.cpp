// Issue 13, items 3 and 7: a scene whose triangles (48 bytes each) and
// nodes (64 bytes each) exceed lavapipe's 128 MiB maxStorageBufferRange,
// which capped the GPU builds at about 2M triangles: 3M triangles build
// with the LBVH and H-PLOC (their large arrays through buffer device
// addresses) and trace exactly, ray by ray, through addresses; a kernel
// that would bind them refuses with the sizes instead.
#include <gtest/gtest.h>

#include "bvh/metrics.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/trace_pass.hpp"
#include "ref/brute_force.hpp"
#include "scene/procedural.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using glm::vec3;

TEST(LargeScene, ThreeMillionTrianglesBuildAndTraceExactly) {
  Context& ctx = test::context();
  if (!ctx.device_addresses_enabled())
    GTEST_SKIP() << "the device has no buffer device addresses: scenes beyond maxStorageBufferRange are refused";
  const Scene scene = make_procedural_scene("procedural:terrain:3000000");
  const uint64_t range = ctx.info().max_storage_buffer_range;
  const bool beyond = uint64_t(scene.triangle_count()) * sizeof(gpu::GpuTriangle) > range;
  SCOPED_TRACE(beyond ? "triangles and nodes beyond maxStorageBufferRange" : "within this device's binding range");

  // Rays from above onto the terrain, and random ones through its box.
  std::vector<Ray> rays = test::random_rays(Bounds{vec3(0, 0, -12), vec3(100, 100, 12)}, 3000, 21);
  for (int i = 0; i < 3000; ++i) {
    const float x = 100.0f * float((i * 37) % 1000) / 1000.0f, y = 100.0f * float((i * 91) % 997) / 997.0f;
    rays.push_back(Ray{glm::vec4(x, y, 50.0f, 0.0f), glm::vec4(0.001f * float(i % 7), 0.0f, -1.0f, 1e30f)});
  }
  const std::vector<RefHit> ref = ReferenceBvh(scene.positions, CpuBuilder::SahBinned).trace_all(rays);

  TracePass tracer(ctx);
  for (BuilderKind builder : {BuilderKind::Lbvh30, BuilderKind::Hploc}) {
    SCOPED_TRACE(builder_name(builder));
    BuiltBvh built = build_bvh(ctx, scene, builder);
    ASSERT_EQ(built.gpu.triangle_count, scene.triangle_count());
    {
      const Bvh downloaded = download_bvh(ctx, built.gpu);
      auto problems = validate_bvh(downloaded, make_build_input(scene.positions));
      EXPECT_TRUE(problems.empty()) << problems.size() << " problems, first: " << problems.front();
    }
    TraceResult result = tracer.trace(built.gpu, rays, false, TraceAccess::Addresses);
    EXPECT_EQ(result.stats.stack_overflows, 0u);
    HitComparison cmp;
    uint64_t hits = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
      compare_hit(scene.positions, rays[i], result.hits[i], ref[i], cmp);
      hits += result.hits[i].prim != gpu::HIT_NONE;
    }
    EXPECT_TRUE(cmp.exact()) << cmp.summary();
    EXPECT_GT(hits, 3000u) << "the rays from above hit the terrain";
    if (beyond) {  // binding the nodes is refused, naming the limit
      try {
        tracer.trace(built.gpu, rays, false, TraceAccess::Bindings);
        ADD_FAILURE() << "a bound trace of a BVH beyond maxStorageBufferRange did not throw";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("maxStorageBufferRange"), std::string::npos) << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace vkrt
