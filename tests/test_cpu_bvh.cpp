// CPU BVH builders, metrics and validator (CpuBvh*), and the double-precision
// reference (Reference*). The reference is tested on hand-made cases first,
// then the BVH-accelerated reference against brute force, ray by ray.
#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bvh/bvh.hpp"
#include "bvh/metrics.hpp"
#include "ref/brute_force.hpp"
#include "scene/gltf_loader.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using glm::vec3;
constexpr CpuBuilder kBuilders[] = {CpuBuilder::SahSweep, CpuBuilder::SahBinned, CpuBuilder::MedianObject,
                                    CpuBuilder::MedianSpatial};

const char* builder_name(CpuBuilder b) {
  switch (b) {
    case CpuBuilder::SahSweep: return "SahSweep";
    case CpuBuilder::SahBinned: return "SahBinned";
    case CpuBuilder::MedianObject: return "MedianObject";
    case CpuBuilder::MedianSpatial: return "MedianSpatial";
  }
  return "?";
}

// --- BVH checks ------------------------------------------------------------------
void expect_valid(const Bvh& bvh, const BuildInput& in, const std::string& what) {
  const auto problems = validate_bvh(bvh, in);
  EXPECT_TRUE(problems.empty()) << what << ": " << problems.size() << " problems, first: "
                                << (problems.empty() ? "" : problems[0]);
}

bool identical(const Bvh& a, const Bvh& b) {
  // memcmp of two empty vectors would pass it null pointers (undefined, even for 0 bytes).
  return a.nodes.size() == b.nodes.size() && a.prim_ids == b.prim_ids &&
         (a.nodes.empty() || std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(BvhNode)) == 0);
}

// The union of a child's primitive boxes (explicit stack).
Bounds subtree_union(const Bvh& bvh, const BuildInput& in, const ChildBox& root) {
  Bounds b;
  std::vector<ChildBox> stack{root};
  while (!stack.empty()) {
    const ChildBox c = stack.back();
    stack.pop_back();
    if (c.count > 0)
      for (uint32_t k = c.ref; k < c.ref + c.count; ++k) b.grow(in.boxes[bvh.prim_ids[k]]);
    else
      for (const ChildBox& g : bvh.nodes[c.ref].child) stack.push_back(g);
  }
  return b;
}

TEST(CpuBvhBuild, RandomSizesAllBuilders) {
  for (uint32_t n : {0u, 1u, 2u, 3u, 19u, 2001u}) {
    const BuildInput in = make_build_input(test::random_triangles(n, n + 7));
    for (CpuBuilder b : kBuilders) {
      const std::string what = std::string(builder_name(b)) + " n=" + std::to_string(n);
      const Bvh bvh = build_cpu_bvh(in, b);
      expect_valid(bvh, in, what);
      EXPECT_EQ(bvh.prim_ids.size(), n) << what;
      EXPECT_TRUE(identical(bvh, build_cpu_bvh(in, b))) << what << ": not deterministic";
      if (n == 0) {
        EXPECT_TRUE(bvh.nodes.empty()) << what;
      }
      if (n == 1) {
        ASSERT_EQ(bvh.nodes.size(), 1u) << what;
        EXPECT_EQ(bvh.nodes[0].child[0].count, 1u);
        EXPECT_EQ(bvh.nodes[0].child[1].ref, gpu::BVH_EMPTY);
        EXPECT_EQ(bvh.nodes[0].child[1].count, 0u);
        EXPECT_DOUBLE_EQ(compute_metrics(bvh).sah_cost, SAH_INTERSECTION_COST);
      }
      if (n >= 2) {
        EXPECT_EQ(compute_metrics(bvh).leaves, compute_metrics(bvh).nodes + 1) << what;
      }
    }
  }
}

TEST(CpuBvhBuild, ChildBoxesAreExactUnionsInPreorder) {
  const BuildInput in = make_build_input(test::random_triangles(2001, 3));
  for (CpuBuilder b : kBuilders) {
    const Bvh bvh = build_cpu_bvh(in, b);
    for (uint32_t i = 0; i < bvh.nodes.size(); ++i) {
      for (int s = 0; s < 2; ++s) {
        const ChildBox& c = bvh.nodes[i].child[s];
        const Bounds u = subtree_union(bvh, in, c);
        EXPECT_TRUE(u.lo == c.lo && u.hi == c.hi) << builder_name(b) << " node " << i;
        if (c.count == 0) {
          EXPECT_GT(c.ref, i) << "preorder: children after their parent";
        }
      }
      // Preorder, left child first: an internal left child is the next node.
      if (bvh.nodes[i].child[0].count == 0) {
        EXPECT_EQ(bvh.nodes[i].child[0].ref, i + 1);
      }
    }
  }
}

TEST(CpuBvhBuild, HundredThousandCopiesOfOneTriangle) {
  std::vector<vec3> p;
  for (int i = 0; i < 100000; ++i) p.insert(p.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const BuildInput in = make_build_input(p);
  for (CpuBuilder b : kBuilders) {
    const auto start = std::chrono::steady_clock::now();
    const Bvh bvh = build_cpu_bvh(in, b);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    expect_valid(bvh, in, builder_name(b));
    const BvhMetrics m = compute_metrics(bvh);
    EXPECT_LE(m.max_depth, 20u) << builder_name(b) << ": coincident centroids split by count";
    EXPECT_LT(ms, 5000.0) << builder_name(b);
  }
}

TEST(CpuBvhBuild, FlatSceneAndCaterpillar) {
  std::vector<vec3> flat;  // a 64 x 64 grid of quads in the plane z = 0
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const vec3 a(x, y, 0), b(x + 1, y, 0), c(x + 1, y + 1, 0), d(x, y + 1, 0);
      flat.insert(flat.end(), {a, b, c, a, c, d});
    }
  std::vector<vec3> chain;  // centroids at 1.5^i: a spatial median peels one per level
  for (int i = 0; i < 200; ++i) {
    const float x = std::pow(1.5f, float(i));
    chain.insert(chain.end(), {{x, 0, 0}, {x * 1.01f, 0, 0}, {x, x * 0.01f, 0}});
  }
  for (const auto* p : {&flat, &chain}) {
    const BuildInput in = make_build_input(*p);
    for (CpuBuilder b : kBuilders) {
      const Bvh bvh = build_cpu_bvh(in, b);
      expect_valid(bvh, in, builder_name(b));
      const BvhMetrics m = compute_metrics(bvh);
      EXPECT_TRUE(std::isfinite(m.sah_cost)) << builder_name(b);
      EXPECT_LE(m.max_depth, gpu::BVH_MAX_DEPTH) << builder_name(b);
    }
  }
  const BvhMetrics spatial = compute_metrics(build_cpu_bvh(make_build_input(chain), CpuBuilder::MedianSpatial));
  EXPECT_GT(spatial.max_depth, detail::MEDIAN_GUARD_DEPTH) << "the caterpillar should reach the depth guard";
}

// The textbook sweep: re-sort every node's primitives on every axis. The
// builder sorts once and partitions; both must give the same tree.
struct NaiveSweep {
  const BuildInput& in;
  detail::BuildTree tree;

  static float half_area(const Bounds& b) {
    const vec3 e = b.extent();
    return e.x * e.y + e.y * e.z + e.z * e.x;
  }
  std::vector<uint32_t> sorted(std::vector<uint32_t> ids, int a) const {
    std::sort(ids.begin(), ids.end(), [&](uint32_t x, uint32_t y) {
      return std::pair(in.centroids[x][a], x) < std::pair(in.centroids[y][a], y);
    });
    return ids;
  }
  uint32_t build(const std::vector<uint32_t>& ids, uint32_t depth) {  // returns the node
    const uint32_t node = static_cast<uint32_t>(tree.nodes.size()), n = static_cast<uint32_t>(ids.size());
    tree.nodes.emplace_back();
    for (uint32_t id : ids) tree.nodes[node].box.grow(in.boxes[id]);
    double best = INFINITY;
    int axis = -1;
    uint32_t left = 0;
    for (int a = 0; a < 3 && n > 1; ++a) {
      const std::vector<uint32_t> o = sorted(ids, a);
      for (uint32_t i = 1; i < n; ++i) {
        Bounds l, r;
        for (uint32_t k = 0; k < n; ++k) (k < i ? l : r).grow(in.boxes[o[k]]);
        const double cost = double(half_area(l)) * i + double(half_area(r)) * (n - i);
        const auto off = [n](uint32_t k) { return std::abs(2 * int(k) - int(n)); };
        if (cost < best || (cost == best && off(i) < off(left))) best = cost, axis = a, left = i;
      }
    }
    const double area = half_area(tree.nodes[node].box);
    if (n == 1 || (depth > 1 && n <= 8 && area + best >= n * area)) {
      tree.nodes[node].first = static_cast<uint32_t>(tree.prim_ids.size());
      tree.nodes[node].count = n;
      for (uint32_t id : sorted(ids, 0)) tree.prim_ids.push_back(id);
      return node;
    }
    const std::vector<uint32_t> o = sorted(ids, axis);
    const uint32_t l = build({o.begin(), o.begin() + left}, depth + 1);
    const uint32_t r = build({o.begin() + left, o.end()}, depth + 1);
    tree.nodes[node].left = l;
    tree.nodes[node].right = r;
    return node;
  }
};

TEST(CpuBvhBuild, SweepMatchesNaiveResortingSah) {
  for (uint32_t n : {2u, 3u, 19u, 300u}) {
    const BuildInput in = make_build_input(test::random_triangles(n, 100 + n, 0.3f));
    NaiveSweep naive{in, {}};
    std::vector<uint32_t> all(n);
    std::iota(all.begin(), all.end(), 0u);
    naive.build(all, 1);
    EXPECT_TRUE(identical(build_cpu_bvh(in, CpuBuilder::SahSweep), detail::flatten_build_tree(naive.tree))) << n;
  }
}

TEST(CpuBvhMetrics, TwoTrianglesByHand) {
  // Two triangles with boxes [0,1]x[0,1]x0 and [2,3]x[0,1]x0: flat boxes.
  const std::vector<vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {2, 1, 0}};
  const Bvh bvh = build_cpu_bvh(make_build_input(p), CpuBuilder::SahSweep);
  const BvhMetrics m = compute_metrics(bvh);
  // Root box [0,3]x[0,1]x0: area 2*3 = 6; each leaf 2*1 = 2.
  EXPECT_DOUBLE_EQ(m.sah_cost, SAH_TRAVERSAL_COST + SAH_INTERSECTION_COST * (2.0 / 6 + 2.0 / 6));
  EXPECT_EQ(m.nodes, 1u);
  EXPECT_EQ(m.leaves, 2u);
  EXPECT_EQ(m.max_depth, 2u);
  EXPECT_EQ(m.bytes, sizeof(BvhNode) + 2 * 4);
  EXPECT_EQ(m.leaf_size_histogram, (std::vector<uint32_t>{0, 2}));
}

// --- The validator catches corruption ----------------------------------------------
class CpuBvhValidator : public testing::Test {
 protected:
  BuildInput in = make_build_input(test::random_triangles(200, 11));
  Bvh bvh = build_cpu_bvh(in, CpuBuilder::SahSweep);
  void SetUp() override { ASSERT_TRUE(validate_bvh(bvh, in).empty()); }
  ChildBox* first_leaf() {
    for (auto& n : bvh.nodes)
      for (auto& c : n.child)
        if (c.count > 0) return &c;
    return nullptr;
  }
};

// The validator reports a problem that mentions `word`.
void expect_problem(const Bvh& bvh, const BuildInput& in, const std::string& word) {
  const auto problems = validate_bvh(bvh, in);
  bool found = false;
  for (const auto& p : problems) found |= p.find(word) != std::string::npos;
  EXPECT_TRUE(found) << "no problem mentions '" << word << "'; " << problems.size() << " problems"
                     << (problems.empty() ? "" : ", first: " + problems[0]);
}

TEST_F(CpuBvhValidator, CatchesDuplicatePrimId) {
  bvh.prim_ids[1] = bvh.prim_ids[0];
  expect_problem(bvh, in, "referenced 2 times");
}
TEST_F(CpuBvhValidator, CatchesShrunkChildBox) {
  bvh.nodes[0].child[0].hi = bvh.nodes[0].child[0].lo;
  expect_problem(bvh, in, "not inside its parent's box");
}
TEST_F(CpuBvhValidator, CatchesShrunkLeafBox) {
  ChildBox* leaf = first_leaf();
  leaf->hi = 0.5f * (leaf->lo + leaf->hi);
  expect_problem(bvh, in, "not inside its leaf box");
}
TEST_F(CpuBvhValidator, CatchesCycleAndBadRefs) {
  ASSERT_GT(bvh.nodes.size(), 2u);
  bvh.nodes.back().child[0].count = 0;  // points back to the root: a cycle
  bvh.nodes.back().child[0].ref = 0;
  expect_problem(bvh, in, "reached twice");
  EXPECT_EQ(compute_metrics(bvh).nodes, bvh.nodes.size());  // metrics survive it
  bvh.nodes.back().child[0].ref = 1000000;
  expect_problem(bvh, in, "refers to node 1000000");
  first_leaf()->count = 1000000;
  expect_problem(bvh, in, "exceeds prim_ids");
}
TEST_F(CpuBvhValidator, CatchesEmptyChildAndMissingPrims) {
  bvh.nodes[0].child[1] = {vec3(INFINITY), gpu::BVH_EMPTY, vec3(-INFINITY), 0};
  expect_problem(bvh, in, "is empty");
  expect_problem(Bvh(), in, "no nodes");
  bvh.prim_ids.pop_back();
  expect_problem(bvh, in, "prim_ids has 199 entries");
}
TEST_F(CpuBvhValidator, DepthLimitIsExact) {
  // A chain: node i = {leaf i, node i+1}, all boxes equal; the last node has
  // two leaves at depth n + 1. Valid up to BVH_MAX_DEPTH, not one more.
  for (uint32_t n : {gpu::BVH_MAX_DEPTH - 1, gpu::BVH_MAX_DEPTH}) {
    std::vector<vec3> p;
    for (uint32_t i = 0; i < n + 1; ++i) p.insert(p.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const BuildInput chain_in = make_build_input(p);
    Bvh chain;
    for (uint32_t i = 0; i <= n; ++i) chain.prim_ids.push_back(i);
    const vec3 lo(0), hi(1, 1, 0);
    for (uint32_t i = 0; i < n; ++i)
      chain.nodes.push_back({{{lo, i, hi, 1}, {lo, i + 1, hi, i + 1 == n ? 1u : 0u}}});
    EXPECT_EQ(compute_metrics(chain).max_depth, n + 1);
    if (n + 1 <= gpu::BVH_MAX_DEPTH) {
      EXPECT_TRUE(validate_bvh(chain, chain_in).empty()) << n;
    } else {
      expect_problem(chain, chain_in, "depth");
    }
  }
}

// --- Shared scenes (value-parameterized: scene x builder) ---------------------------
// The last scene loaded, kept for the next test case (cases run scene by scene).
const BuildInput& scene_input(const std::string& path) {
  static std::string loaded;
  static BuildInput input;
  if (loaded != path) {
    input = make_build_input(load_gltf(path).positions);
    loaded = path;
  }
  return input;
}

class CpuBvhScene : public testing::TestWithParam<std::tuple<test::SharedScene, CpuBuilder>> {};

TEST_P(CpuBvhScene, ValidAndReported) {
  const auto& [scene, builder] = GetParam();
  if (scene.path.empty()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  const BuildInput& in = scene_input(scene.path);
  const auto start = std::chrono::steady_clock::now();
  const Bvh bvh = build_cpu_bvh(in, builder);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  expect_valid(bvh, in, scene.name);
  const BvhMetrics m = compute_metrics(bvh);
  std::printf("[ scene    ] %s %s: tris=%zu sah=%.3f nodes=%u depth=%u build_ms=%.1f\n", scene.name.c_str(),
              builder_name(builder), in.boxes.size(), m.sah_cost, m.nodes, m.max_depth, ms);
}

INSTANTIATE_TEST_SUITE_P(CpuBvhShared, CpuBvhScene,
                         testing::Combine(testing::ValuesIn(test::shared_scenes_or_placeholder()),
                                          testing::ValuesIn(kBuilders)),
                         [](const auto& info) {
                           return std::get<0>(info.param).name + "_" + builder_name(std::get<1>(info.param));
                         });

class CpuBvhSceneSah : public testing::TestWithParam<test::SharedScene> {};

TEST_P(CpuBvhSceneSah, SweepNotWorseThanMedians) {
  const test::SharedScene& scene = GetParam();
  if (scene.path.empty()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  const BuildInput& in = scene_input(scene.path);
  const double sweep = compute_metrics(build_cpu_bvh(in, CpuBuilder::SahSweep)).sah_cost;
  EXPECT_LE(sweep, compute_metrics(build_cpu_bvh(in, CpuBuilder::MedianObject)).sah_cost);
  EXPECT_LE(sweep, compute_metrics(build_cpu_bvh(in, CpuBuilder::MedianSpatial)).sah_cost);
}

// Binned SAH (32 bins, 2 threads): close to the sweep, and the same BVH on
// 1, 2 and 3 threads and on every run (no dependence on thread timing).
TEST_P(CpuBvhSceneSah, BinnedCloseToSweepAndDeterministic) {
  const test::SharedScene& scene = GetParam();
  if (scene.path.empty()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  const BuildInput& in = scene_input(scene.path);
  const double sweep = compute_metrics(build_cpu_bvh(in, CpuBuilder::SahSweep)).sah_cost;
  const Bvh binned = build_cpu_bvh(in, CpuBuilder::SahBinned);
  const double ratio = compute_metrics(binned).sah_cost / sweep;
  std::printf("[ binned   ] %s: SAH binned / sweep = %.4f\n", scene.name.c_str(), ratio);
  EXPECT_LE(ratio, in.boxes.size() >= 10000 ? 1.03 : 1.10) << scene.name;
  if (in.boxes.size() > 200000) return;  // the big ones: SAH only, keep the suite fast
  for (uint32_t threads : {1u, 2u, 3u}) {
    CpuBuildOptions options;
    options.threads = threads;
    const Bvh again = build_cpu_bvh(in, CpuBuilder::SahBinned, options);
    ASSERT_EQ(again.prim_ids, binned.prim_ids) << threads << " threads";
    ASSERT_EQ(again.nodes.size(), binned.nodes.size()) << threads << " threads";
    EXPECT_EQ(std::memcmp(again.nodes.data(), binned.nodes.data(), binned.nodes.size() * sizeof(BvhNode)), 0)
        << threads << " threads";
  }
}

INSTANTIATE_TEST_SUITE_P(CpuBvhShared, CpuBvhSceneSah, testing::ValuesIn(test::shared_scenes_or_placeholder()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace vkrt
