// GPU traversal of every builder's BVH against the double-precision
// reference, per ray (HARD_CASES.md categories), on real and hard scenes.
#include <optional>

#include <gtest/gtest.h>

#include "bvh/metrics.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/trace_pass.hpp"
#include "gpu/wide_encode_pass.hpp"
#include "ref/brute_force.hpp"
#include "scene/gltf_loader.hpp"
#include "test_support.hpp"
#include "trace_helpers.hpp"

namespace vkrt {
namespace {

struct TraceCase {
  test::SharedScene scene;
  BuilderKind builder;
};

std::vector<TraceCase> trace_cases() {
  std::vector<TraceCase> out;
  for (const auto& s : test::shared_scenes_or_placeholder())
    for (BuilderKind b : all_builders())
      // The 1M-triangle scene only with the default builder: keeps the suite short.
      if (s.triangles <= 300000 || b == DEFAULT_BUILDER) out.push_back({s, b});
  return out;
}

void PrintTo(const TraceCase& c, std::ostream* os) { *os << c.scene.name << "/" << builder_name(c.builder); }

class TraceSharedScene : public testing::TestWithParam<TraceCase> {};

TEST_P(TraceSharedScene, AgreesWithReferencePerRay) {
  const TraceCase& c = GetParam();
  if (c.scene.path.empty()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  Scene scene = load_gltf(c.scene.path);
  BuiltBvh built = build_bvh(test::context(), scene, c.builder);

  Bvh downloaded = download_bvh(test::context(), built.gpu);
  auto problems = validate_bvh(downloaded, make_build_input(scene.positions));
  ASSERT_TRUE(problems.empty()) << problems.front();

  std::vector<Ray> rays = test::camera_rays(scene.bounds(), 64, 64);
  auto random = test::random_rays(scene.bounds(), 4096, 7);
  rays.insert(rays.end(), random.begin(), random.end());
  const std::vector<RefHit> ref = trace_reference_bvh(scene.positions, rays);  // once for the five structures
  test::expect_exact_trace(scene.positions, built.gpu, rays, ref);
  // The wide layouts encoded from this BVH: valid, and the same per-ray agreement.
  for (Accel layout : {Accel::Bvh4, Accel::Bvh8}) {
    SCOPED_TRACE(accel_name(layout));
    const WideBvh wide = wide_bvh_of(test::context(), scene, built, layout);
    const auto wide_problems = validate_wide_bvh(wide, scene.positions);
    ASSERT_TRUE(wide_problems.empty()) << wide_problems.front();
    test::expect_exact_trace(scene.positions, upload_wide_bvh(test::context(), scene.positions, wide), rays, ref);
    if (is_gpu_builder(c.builder)) {  // the GPU encoder's wide BVH: valid, the same tree shape, exact
      SCOPED_TRACE("GPU encoder");
      std::optional<WideEncodeResult> tried;
      try {
        tried = WideEncodePass(test::context()).encode(built.gpu, bvh_width(layout));
      } catch (const Error& e) {
        // Collapsed leaves (hploc) may need the host encoder's grouping:
        // the GPU encoder refuses them, and encode_layout falls back.
        EXPECT_GT(builder_info(c.builder).max_leaf_size, 1u) << e.what();
        continue;
      }
      const WideEncodeResult& encoded = *tried;
      const WideBvh gpu_wide = download_wide_bvh(test::context(), encoded.gpu, encoded.depth);
      const auto gpu_problems = validate_wide_bvh(gpu_wide, scene.positions);
      ASSERT_TRUE(gpu_problems.empty()) << gpu_problems.front();
      EXPECT_EQ(gpu_wide.node_count, wide.node_count);
      EXPECT_EQ(gpu_wide.max_depth, wide.max_depth);
      EXPECT_NEAR(wide_sah_cost(gpu_wide), wide_sah_cost(wide), 0.01 * wide_sah_cost(wide));
      test::expect_exact_trace(scene.positions, encoded.gpu, rays, ref);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, TraceSharedScene, testing::ValuesIn(trace_cases()),
                         [](const testing::TestParamInfo<TraceCase>& info) {
                           std::string b = builder_name(info.param.builder);
                           for (char& ch : b) if (ch == '-') ch = '_';
                           return info.param.scene.name + "_" + b;
                         });

}  // namespace
}  // namespace vkrt
