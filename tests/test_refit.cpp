// Issue 13, item 4: the GPU refit. A tree built on frame 0 of a deforming
// terrain and refitted to later frames holds exactly the boxes the CPU
// reference fits to the moved triangles over the frame-0 topology, is a
// valid BVH of the moved scene, and traces it exactly, ray by ray.
#include <algorithm>
#include <cstring>
#include <fstream>
#include <numeric>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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

// The CPU reference: the tree's own topology (its nodes and leaf order as
// built on frame 0), boxes fitted to `moved` by lbvh::fit_boxes.
std::vector<BvhNode> reference_refit(const Bvh& frame0_tree, const std::vector<vec3>& moved) {
  lbvh::Topology topo;
  topo.nodes = frame0_tree.nodes;
  lbvh::fit_boxes(topo, lbvh::canonical_positions(moved), frame0_tree.prim_ids);
  return topo.nodes;
}

class Refit : public testing::TestWithParam<BuilderKind> {};

TEST_P(Refit, MovedTerrainGetsExactBoxesAndTracesExactly) {
  const std::string spec = "procedural:terrain:6000";
  Scene frame0 = make_procedural_scene(spec);
  BuiltBvh built = build_bvh(test::context(), frame0, GetParam(), nullptr, true);
  ASSERT_TRUE(built.refit_topology.has_value());
  const Bvh frame0_tree = download_bvh(test::context(), built.gpu);
  RefitPass& refit = test::context().per_context<RefitPass>();
  for (float time : {0.5f, 1.0f, 0.0f}) {
    SCOPED_TRACE("time " + std::to_string(time));
    Scene moved = make_procedural_scene(spec, time);
    ASSERT_EQ(moved.positions.size(), frame0.positions.size());
    if (time != 0.0f) ASSERT_NE(moved.positions, frame0.positions) << "the terrain does not move";
    Buffer input = upload_lbvh_input(test::context(), moved.positions);
    refit.refit(built.gpu, *built.refit_topology, input);

    std::vector<BvhNode> expected = reference_refit(frame0_tree, moved.positions);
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

INSTANTIATE_TEST_SUITE_P(Builders, Refit, testing::Values(BuilderKind::Lbvh30, BuilderKind::Lbvh63, BuilderKind::LbvhKarras,
                                                         BuilderKind::Hploc),
                         [](const testing::TestParamInfo<BuilderKind>& info) {
                           std::string name = builder_name(info.param);
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

// The smallest trees: 1, 2 and 3 triangles moved by a translation and a
// stretch; the refit equals the host's fit and the moved triangles trace.
TEST(Refit, TinyScenes) {
  for (uint32_t n : {1u, 2u, 3u}) {
    for (BuilderKind kind : {BuilderKind::Lbvh30, BuilderKind::Hploc}) {
      SCOPED_TRACE(std::to_string(n) + " triangles, " + builder_name(kind));
      Scene scene;
      scene.positions = test::random_triangles(n, 40 + n);
      scene.material_ids.assign(n, 0);
      BuiltBvh built = build_bvh(test::context(), scene, kind, nullptr, true);
      const Bvh frame0_tree = download_bvh(test::context(), built.gpu);
      std::vector<vec3> moved = scene.positions;
      for (vec3& v : moved) v = vec3(2.0f * v.x + 0.5f, v.y - 0.25f, 0.5f * v.z);
      Buffer input = upload_lbvh_input(test::context(), moved);
      test::context().per_context<RefitPass>().refit(built.gpu, *built.refit_topology, input);
      const std::vector<BvhNode> expected = reference_refit(frame0_tree, moved);
      const Bvh got = download_bvh(test::context(), built.gpu);
      ASSERT_EQ(got.nodes.size(), expected.size());
      size_t differing = 0;
      for (size_t i = 0; i < expected.size(); ++i)
        differing += std::memcmp(&got.nodes[i], &expected[i], sizeof(BvhNode)) != 0;
      EXPECT_EQ(differing, 0u);
      auto problems = validate_bvh(got, make_build_input(moved));
      EXPECT_TRUE(problems.empty()) << problems.front();
    }
  }
}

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

namespace vkrt {
namespace {

// vkrt bench --refit: a record per GPU builder with per-frame figures, and
// the rule run live: until its first rebuild the ruled tree is the
// refit-only tree (the same SAH), a rebuild frame has the fresh tree's SAH,
// and a refit frame stays within the rule's bound of the fresh SAH growth.
TEST(BenchRefit, RecordsFollowTheRule) {
  const std::string json_path = test::temp_path("refit.json");
  test::RunResult r = test::run_vkrt("bench procedural:terrain:5000 --refit --frames 12 --rebuild-at 1.05 "
                                     "--builders lbvh,sah-binned --json " + json_path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sah-binned: skipped (refit is for the GPU builders' trees)"), std::string::npos) << r.output;
  std::ifstream in(json_path);
  const nlohmann::json records = nlohmann::json::parse(in);
  ASSERT_EQ(records.size(), 1u);
  const nlohmann::json& rec = records[0];
  EXPECT_EQ(rec["mode"], "refit");
  EXPECT_EQ(rec["builder"], "lbvh");
  ASSERT_EQ(rec["per_frame"].size(), 12u);
  EXPECT_GT(rec["refit_ms"].get<double>(), 0.0);
  EXPECT_GT(rec["rebuild_ms"].get<double>(), 0.0);
  bool rebuilt = false;
  uint32_t rebuilds = 0;
  double built_sah = 0;  // the ruled tree's SAH when last rebuilt
  for (const auto& f : rec["per_frame"]) {
    SCOPED_TRACE(f.dump());
    EXPECT_GT(f["refit_sah"].get<double>(), 0.0);
    if (f["ruled"] == "rebuild") {
      ++rebuilds;
      rebuilt = true;
      built_sah = f["ruled_sah"].get<double>();
      EXPECT_EQ(f["ruled_sah"].get<double>(), f["rebuild_sah"].get<double>());
      EXPECT_GT(f["ruled_ms"].get<double>(), f["rebuild_ms"].get<double>()) << "the deciding refit counts too";
    } else if (!rebuilt) {
      EXPECT_EQ(f["ruled_sah"].get<double>(), f["refit_sah"].get<double>());
    } else {  // a refit frame after a rebuild stays within the rule's bound
      EXPECT_LE(f["ruled_sah"].get<double>(), 1.05 * built_sah * (1 + 1e-6));
    }
  }
  EXPECT_EQ(rec["rule"]["rebuilds"].get<uint32_t>(), rebuilds);
  EXPECT_GT(rebuilds, 0u) << "the terrain moves: a 5% bound is crossed within 12 frames";
  EXPECT_GT(rec["final_sah_growth"].get<double>(), 1.0);
}

TEST(BenchRefit, RefusesASceneThatDoesNotMove) {
  test::RunResult r = test::run_vkrt("bench procedural:spheres:3000 --refit --frames 2");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--refit needs a deforming scene"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace vkrt
