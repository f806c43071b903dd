// Issue 13, item 4: the GPU refit. A tree built on frame 0 of a deforming
// terrain and refitted to later frames holds exactly the boxes the CPU
// reference fits to the moved triangles over the frame-0 topology, is a
// valid BVH of the moved scene, and traces it exactly, ray by ray.
#include <cstring>
#include <numeric>

#include <gtest/gtest.h>

#include "bvh/lbvh_reference.hpp"
#include "bvh/metrics.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/lbvh_builder.hpp"
#include "gpu/refit_pass.hpp"
#include "scene/procedural.hpp"
#include "test_support.hpp"
#include "trace_helpers.hpp"

namespace vkrt {
namespace {

using glm::vec3;

// The CPU reference: frame 0's Morton order and Karras topology, boxes fitted to `moved`.
std::vector<BvhNode> reference_refit(const std::vector<vec3>& frame0, const std::vector<vec3>& moved) {
  std::vector<vec3> p = lbvh::canonical_positions(frame0);
  lbvh::SceneBounds bounds = lbvh::compute_bounds(p, 30);
  std::vector<uint64_t> codes = lbvh::morton_codes(p, bounds, 30);
  std::vector<uint32_t> prims(codes.size());
  std::iota(prims.begin(), prims.end(), 0u);
  lbvh::sort_pairs(codes, prims);
  lbvh::Topology topo = lbvh::karras_topology(codes, 32);
  lbvh::fit_boxes(topo, lbvh::canonical_positions(moved), prims);
  return topo.nodes;
}

class Refit : public testing::TestWithParam<BuilderKind> {};

TEST_P(Refit, MovedTerrainGetsExactBoxesAndTracesExactly) {
  const std::string spec = "procedural:terrain:6000";
  Scene frame0 = make_procedural_scene(spec);
  BuiltBvh built = build_bvh(test::context(), frame0, GetParam(), nullptr, true);
  ASSERT_TRUE(built.refit_topology.has_value());
  RefitPass& refit = test::context().per_context<RefitPass>();
  for (float time : {0.5f, 1.0f, 0.0f}) {
    SCOPED_TRACE("time " + std::to_string(time));
    Scene moved = make_procedural_scene(spec, time);
    ASSERT_EQ(moved.positions.size(), frame0.positions.size());
    if (time != 0.0f) ASSERT_NE(moved.positions, frame0.positions) << "the terrain does not move";
    Buffer input = upload_lbvh_input(test::context(), moved.positions);
    refit.refit(built.gpu, *built.refit_topology, input);

    std::vector<BvhNode> expected = reference_refit(frame0.positions, moved.positions);
    Bvh downloaded = download_bvh(test::context(), built.gpu);
    ASSERT_EQ(downloaded.nodes.size(), expected.size());
    size_t differing = 0;
    for (size_t i = 0; i < expected.size(); ++i)
      differing += std::memcmp(&downloaded.nodes[i], &expected[i], sizeof(BvhNode)) != 0;
    EXPECT_EQ(differing, 0u) << "refitted nodes differing from the reference";
    auto problems = validate_bvh(downloaded, make_build_input(moved.positions));
    EXPECT_TRUE(problems.empty()) << problems.front();
    std::vector<Ray> rays = test::random_rays(Bounds{vec3(0, 0, -12), vec3(100, 100, 12)}, 3000, 7);
    test::expect_exact_trace(moved.positions, built.gpu, rays);
  }
}

INSTANTIATE_TEST_SUITE_P(Builders, Refit, testing::Values(BuilderKind::Lbvh30, BuilderKind::LbvhKarras),
                         [](const testing::TestParamInfo<BuilderKind>& info) {
                           std::string name = builder_name(info.param);
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

TEST(Refit, KeepsNothingUnlessAsked) {
  Scene scene = make_procedural_scene("procedural:terrain:100");
  EXPECT_FALSE(build_bvh(test::context(), scene, BuilderKind::Lbvh30).refit_topology.has_value());
  EXPECT_FALSE(build_bvh(test::context(), scene, BuilderKind::SahBinned, nullptr, true).refit_topology.has_value());
}

TEST(Refit, RefusesAnotherTriangleCount) {
  Scene scene = make_procedural_scene("procedural:terrain:100");
  BuiltBvh built = build_bvh(test::context(), scene, BuilderKind::Lbvh30, nullptr, true);
  Buffer input = upload_lbvh_input(test::context(), make_procedural_scene("procedural:terrain:99").positions);
  EXPECT_THROW(test::context().per_context<RefitPass>().refit(built.gpu, *built.refit_topology, input), Error);
}

TEST(ProceduralTerrain, OnlyTheTerrainDeforms) {
  EXPECT_THROW(make_procedural_scene("procedural:spheres:3000", 0.5f), Error);
  Scene still = make_procedural_scene("procedural:terrain:200"), zero = make_procedural_scene("procedural:terrain:200", 0.0f);
  EXPECT_EQ(still.positions, zero.positions);
}

}  // namespace
}  // namespace vkrt
