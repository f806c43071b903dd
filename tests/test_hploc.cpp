// Issue 13, item 2: the H-PLOC builder. Its CPU reference first (the tie
// rule, validity, balance on equal boxes), then the GPU pass against it:
// the same tree, node for node once both are numbered in preorder, on
// random, degenerate and shared scenes; the same tree over 100 builds.
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "bvh/hploc_reference.hpp"
#include "bvh/leaf_collapse.hpp"
#include "bvh/lbvh_reference.hpp"
#include "bvh/metrics.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/lbvh_builder.hpp"
#include "scene/load_scene.hpp"
#include "scene/procedural.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using glm::vec3;

Bounds box(vec3 lo, vec3 hi) { return Bounds{lo, hi}; }

TEST(HplocReference, NearestNeighbourTieRule) {
  // Equal boxes: (0, 1), (2, 3), ... pair up.
  std::vector<Bounds> same(6, box(vec3(0), vec3(1)));
  for (uint32_t j = 0; j < 6; ++j) EXPECT_EQ(hploc::nearest_neighbour(same, j, 8), j ^ 1u) << j;
  // The cheaper union wins over the nearer position; the radius bounds the search.
  std::vector<Bounds> row = {box(vec3(0), vec3(1)), box(vec3(10), vec3(11)), box(vec3(0.5f), vec3(1.5f))};
  EXPECT_EQ(hploc::nearest_neighbour(row, 0, 8), 2u);
  EXPECT_EQ(hploc::nearest_neighbour(row, 0, 1), 1u);
  EXPECT_EQ(hploc::nearest_neighbour(row, 1, 8), 2u);
}

TEST(HplocReference, ValidAndBalancedOnEqualBoxes) {
  for (uint32_t n : {0u, 1u, 2u, 3u, 16u, 17u, 33u, 2001u}) {
    auto p = test::random_triangles(n, n + 3);
    Bvh bvh = hploc::build_reference(p);
    auto problems = validate_bvh(bvh, make_build_input(p));
    EXPECT_TRUE(problems.empty()) << n << " triangles: " << problems.front();
  }
  std::vector<vec3> p;
  for (int i = 0; i < 100000; ++i) p.insert(p.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const BvhMetrics m = compute_metrics(hploc::build_reference(p));
  EXPECT_LE(m.max_depth, 40u) << "100k equal boxes: the tie rule pairs them up, no chain";
}

TEST(HplocReference, SahBetweenLbvhAndSweep) {
  // Spheres of many sizes: the clustering finds what Morton order misses.
  const std::vector<vec3> p = make_procedural_scene("procedural:spheres:20000").positions;
  const double lbvh = compute_metrics(lbvh::build_reference(p, 30)).sah_cost;
  const double hploc = compute_metrics(hploc::build_reference(p)).sah_cost;
  const double sweep = compute_metrics(build_cpu_bvh(make_build_input(p), CpuBuilder::SahSweep)).sah_cost;
  EXPECT_LT(hploc, lbvh);
  EXPECT_LT(hploc, 1.2 * sweep);
}

// The GPU build against the reference: the same tree in preorder, the
// LBVH's leaf order, a valid BVH, and parent links that match the nodes.
void expect_matches_reference_on(Context& ctx, const std::vector<vec3>& input) {
  SCOPED_TRACE(ctx.device_addresses_enabled() ? "large arrays by address" : "large arrays bound");
  std::vector<vec3> p = lbvh::canonical_positions(input);
  const uint32_t n = uint32_t(p.size() / 3);
  SCOPED_TRACE(std::to_string(n) + " triangles");
  Buffer in = upload_lbvh_input(ctx, p);
  LbvhBuffers b = ctx.per_context<LbvhBuilder>().build(in, n, 30, LbvhHierarchy::Hploc);
  const Bvh expected = hploc::build_reference(p);
  Bvh got = download_bvh(ctx, b.bvh);
  EXPECT_EQ(got.prim_ids, expected.prim_ids);
  const std::vector<BvhNode> a = hploc::canonical_node_order(got.nodes), e = hploc::canonical_node_order(expected.nodes);
  ASSERT_EQ(a.size(), e.size());
  size_t differing = 0;
  for (size_t i = 0; i < a.size(); ++i) differing += std::memcmp(&a[i], &e[i], sizeof(BvhNode)) != 0;
  EXPECT_EQ(differing, 0u) << "nodes (in preorder) differing from the reference";
  auto problems = validate_bvh(got, make_build_input(p));
  EXPECT_TRUE(problems.empty()) << problems.front();
  if (n > 1) {  // every child's parent link names the node and slot that hold it
    std::vector<uint32_t> parents = download<uint32_t>(ctx, b.parents, 2 * size_t(n) - 1);
    size_t wrong = parents[0] != gpu::BVH_EMPTY;
    for (uint32_t i = 0; i < got.nodes.size(); ++i)
      for (uint32_t c = 0; c < 2; ++c) {
        const ChildBox& child = got.nodes[i].child[c];
        wrong += parents[child.count ? n - 1 + child.ref : child.ref] != ((i << 1) | c);
      }
    EXPECT_EQ(wrong, 0u) << "parent links";
  }
}

void expect_matches_reference(const std::vector<vec3>& input) {
  expect_matches_reference_on(test::context(), input);
  if (test::context().device_addresses_enabled()) expect_matches_reference_on(test::context_without_addresses(), input);
}

TEST(Hploc, RandomTrianglesAllSizes) {
  for (uint32_t n : {0u, 1u, 2u, 3u, 16u, 17u, 32u, 33u, 2001u, 65537u})
    expect_matches_reference(test::random_triangles(n, n + 1));
}

TEST(Hploc, DegenerateInputs) {
  std::vector<vec3> same;
  for (int i = 0; i < 100000; ++i) same.insert(same.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  expect_matches_reference(same);
  auto flat = test::random_triangles(5000, 3);
  for (auto& v : flat) v.y = 0.0f;
  expect_matches_reference(flat);
  auto far = test::random_triangles(5000, 4);
  for (auto& v : far) v += vec3(1e5f);
  expect_matches_reference(far);
  expect_matches_reference({{-0.0f, 0.0f, -0.0f}, {1, 0, 0}, {0, 1, 0}, {0, -0.0f, 1}, {1, 1, 1}, {0, 0, 1}});
}

TEST(Hploc, SharedScenes) {
  if (!test::shared_scenes_present()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  for (const char* scene : {"stanford-bunny/stanford-bunny.glb", "khronos-DamagedHelmet/DamagedHelmet.glb"}) {
    SCOPED_TRACE(scene);
    const std::string path = test::shared_scenes_dir() + "/" + scene;
    ASSERT_TRUE(std::filesystem::exists(path)) << path << " missing from ../shared/scenes";
    expect_matches_reference(load_scene(path).positions);
  }
}

// The leaf collapse on the host: valid, leaves of at most 8, a lower SAH,
// and nothing collapsed when leaves may hold one triangle.
TEST(HplocReference, CollapseLowersTheSahCost) {
  const std::vector<vec3> p = make_procedural_scene("procedural:spheres:20000").positions;
  const Bvh tree = hploc::build_reference(p);
  const Bvh collapsed = collapse_leaves(tree, 8);
  auto problems = validate_bvh(collapsed, make_build_input(p));
  EXPECT_TRUE(problems.empty()) << problems.front();
  const BvhMetrics before = compute_metrics(tree), after = compute_metrics(collapsed);
  EXPECT_LT(after.sah_cost, before.sah_cost);
  EXPECT_LT(after.nodes, before.nodes);
  EXPECT_LE(after.leaf_size_histogram.size(), 9u);
  EXPECT_GT(after.leaf_size_histogram.size(), 2u) << "some leaves hold several triangles";
  const Bvh none = collapse_leaves(tree, 1);
  EXPECT_EQ(none.nodes.size(), tree.nodes.size());
  EXPECT_EQ(compute_metrics(none).sah_cost, before.sah_cost);
}

// The GPU collapse against the host's: the same nodes (both in preorder)
// and the same triangle order, the triangles where the ids say.
void expect_collapse_matches_reference_on(Context& ctx, const std::vector<vec3>& input) {
  SCOPED_TRACE(ctx.device_addresses_enabled() ? "large arrays by address" : "large arrays bound");
  std::vector<vec3> p = lbvh::canonical_positions(input);
  const uint32_t n = uint32_t(p.size() / 3);
  SCOPED_TRACE(std::to_string(n) + " triangles");
  Buffer in = upload_lbvh_input(ctx, p);
  LbvhBuffers b =
      ctx.per_context<LbvhBuilder>().build(in, n, 30, LbvhHierarchy::Hploc, nullptr, LbvhStage::Complete, 8);
  const Bvh expected = collapse_leaves(hploc::build_reference(p), 8);
  const Bvh got = download_bvh(ctx, b.bvh);
  EXPECT_EQ(got.prim_ids, expected.prim_ids);
  ASSERT_EQ(got.nodes.size(), expected.nodes.size());
  size_t differing = 0;
  for (size_t i = 0; i < got.nodes.size(); ++i) differing += std::memcmp(&got.nodes[i], &expected.nodes[i], sizeof(BvhNode)) != 0;
  EXPECT_EQ(differing, 0u) << "collapsed nodes differing from the reference";
  auto problems = validate_bvh(got, make_build_input(p));
  EXPECT_TRUE(problems.empty()) << problems.front();
  auto triangles = download<gpu::GpuTriangle>(ctx, b.bvh.triangles, n);
  size_t misplaced = 0;
  for (uint32_t k = 0; k < n; ++k) misplaced += vec3(triangles[k].v1) != p[3 * size_t(got.prim_ids[k]) + 1];
  EXPECT_EQ(misplaced, 0u) << "triangles not where their ids say";
}

TEST(Hploc, LeafCollapseMatchesReference) {
  std::vector<std::vector<vec3>> inputs;
  for (uint32_t n : {2u, 3u, 9u, 17u, 33u, 2001u, 65537u}) inputs.push_back(test::random_triangles(n, n + 5));
  std::vector<vec3> same;
  for (int i = 0; i < 100000; ++i) same.insert(same.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  inputs.push_back(same);
  inputs.push_back(make_procedural_scene("procedural:spheres:20000").positions);
  auto flat = test::random_triangles(5000, 3);
  for (auto& v : flat) v.y = 0.0f;
  inputs.push_back(flat);
  for (const auto& p : inputs) {
    expect_collapse_matches_reference_on(test::context(), p);
    if (test::context().device_addresses_enabled()) expect_collapse_matches_reference_on(test::context_without_addresses(), p);
  }
}

TEST(Hploc, SameTreeOverHundredBuilds) {
  // Node numbers come from an atomic counter; the tree may not depend on it.
  auto p = test::random_triangles(20000, 5);
  Buffer in = upload_lbvh_input(test::context(), p);
  LbvhBuilder& builder = test::context().per_context<LbvhBuilder>();
  std::vector<BvhNode> first;
  for (int i = 0; i < 100; ++i) {
    LbvhBuffers b = builder.build(in, 20000, 30, LbvhHierarchy::Hploc);
    auto nodes = hploc::canonical_node_order(download<BvhNode>(test::context(), b.bvh.nodes, b.bvh.node_count));
    if (i == 0) first = nodes;
    ASSERT_EQ(std::memcmp(nodes.data(), first.data(), nodes.size() * sizeof(BvhNode)), 0) << "build " << i;
  }
}

}  // namespace
}  // namespace vkrt
