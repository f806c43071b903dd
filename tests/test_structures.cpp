// The acceleration structures' builders and validators on the host
// (accel/): the grid's resolution heuristic and cells, the octree's overlap
// policy, the k-d tree's SAH sweep against a brute-force SAH, split
// clipping, the empty-space bonus, the ropes; each validator catches a
// missing reference.
#include <random>

#include <gtest/gtest.h>

#include "accel/clip.hpp"
#include "accel/grid.hpp"
#include "accel/kdtree.hpp"
#include "accel/octree.hpp"
#include "scene/procedural.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using glm::vec3;

Bounds box_of(vec3 lo, vec3 hi) {
  Bounds b;
  b.grow(lo);
  b.grow(hi);
  return b;
}

TEST(StructureGrid, ResolutionFollowsTheAspectAndLambda) {
  const glm::uvec3 r = grid_resolution(box_of(vec3(0), vec3(4, 2, 1)), 1000, 2.0f);
  // About 2000 cells in a 4:2:1 box: cells of edge (8 / 2000)^(1/3) = 0.1587:
  // 25.2 x 12.6 x 6.3, rounded.
  EXPECT_EQ(r, glm::uvec3(25, 13, 6));
  const glm::uvec3 flat = grid_resolution(box_of(vec3(0), vec3(10, 10, 0)), 5000, 2.0f);
  EXPECT_EQ(flat.z, 1u);
  EXPECT_EQ(flat.x, 100u);
  EXPECT_EQ(flat.y, 100u);
  const glm::uvec3 line = grid_resolution(box_of(vec3(0), vec3(0, 0, 1)), 64, 1.0f);
  EXPECT_EQ(line, glm::uvec3(1, 1, 64));
  EXPECT_EQ(grid_resolution(box_of(vec3(0), vec3(0)), 1, 2.0f), glm::uvec3(1));
  const glm::uvec3 big = grid_resolution(box_of(vec3(0), vec3(1)), 1ull << 30, 4.0f);
  EXPECT_LE(uint64_t(big.x) * big.y * big.z, gpu::GRID_MAX_CELLS);
}

TEST(StructureGrid, CellsCoverEveryTriangleAndPlanesReachTheBox) {
  for (uint32_t n : {1u, 2u, 19u, 2001u}) {
    const std::vector<vec3> p = test::random_triangles(n, n, 0.3f);
    const Grid g = build_grid(p, 2.0f);
    const auto problems = validate_grid(g, p);
    ASSERT_TRUE(problems.empty()) << problems.front();
    const Bounds b = test::bounds_of(p);
    for (int a = 0; a < 3; ++a) EXPECT_GE(g.hi()[a], b.hi[a]);
    EXPECT_EQ(g.lo, b.lo);
  }
  EXPECT_TRUE(build_grid({}, 2.0f).cells.empty());
}

TEST(StructureGrid, ATriangleOnACellFaceIsInBothCells) {
  // Two triangles filling [0, 2]^2 x {0}, and one in the plane x = 1 (a cell face of a 2 x 2 x 1 grid).
  std::vector<vec3> p = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 0, 0}, {2, 2, 0}, {0, 2, 0},
                         {1, 0, 0}, {1, 2, 0}, {1, 1, 0.0f}};
  Grid g = build_grid(p, 1.0f);
  ASSERT_TRUE(validate_grid(g, p).empty());
  ASSERT_EQ(g.res.x, 2u);
  // Triangle 2 lies on x = 1: in the cells on both sides.
  uint32_t cells_with_2 = 0;
  for (const gpu::GridCell& c : g.cells)
    for (uint32_t i = 0; i < c.count; ++i) cells_with_2 += g.refs[c.first + i] == 2;
  EXPECT_EQ(cells_with_2, 2u * g.res.y);
}

TEST(StructureGrid, ValidatorCatchesAMissingReference) {
  const std::vector<vec3> p = test::random_triangles(500, 3, 0.3f);
  Grid g = build_grid(p, 2.0f);
  ASSERT_TRUE(validate_grid(g, p).empty());
  for (gpu::GridCell& c : g.cells)
    if (c.count > 1) {
      c.count--;  // the last triangle of this cell is lost
      break;
    }
  EXPECT_FALSE(validate_grid(g, p).empty());
}

TEST(StructureClip, ClippedBoxesAreTightAndConservative) {
  const vec3 tri[3] = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  // The corner cell [2, 4] x [2, 4] holds only the hypotenuse's midpoint (2, 2).
  auto corner = clip_triangle_to_box(tri, box_of(vec3(2, 2, -1), vec3(4, 4, 1)));
  ASSERT_TRUE(corner.has_value());
  EXPECT_EQ(corner->lo, vec3(2, 2, 0));
  EXPECT_EQ(corner->hi, vec3(2, 2, 0));
  EXPECT_FALSE(clip_triangle_to_box(tri, box_of(vec3(3, 3, -1), vec3(4, 4, 1))).has_value());
  auto half = clip_triangle_to_box(tri, box_of(vec3(1, -1, -1), vec3(5, 5, 1)));
  ASSERT_TRUE(half.has_value());
  EXPECT_EQ(half->lo, vec3(1, 0, 0));
  EXPECT_EQ(half->hi, vec3(4, 3, 0));
  // A value that float cannot hold is rounded outward.
  const vec3 thin[3] = {{0, 0, 0}, {3, 0, 0}, {0, 3, 0}};
  auto third = clip_triangle_to_box(thin, box_of(vec3(0.1f, -1, -1), vec3(5, 5, 1)));
  ASSERT_TRUE(third.has_value());
  EXPECT_GE(double(third->hi.y), 3.0 - double(0.1f));
  EXPECT_LT(double(third->hi.y), 3.0 - double(0.1f) + 1e-6);
}

// The cost of the best split at the root by brute force: every candidate
// plane of every axis, counted triangle by triangle (the policy of
// kdtree.hpp, with the triangles' own boxes: nothing is clipped at the root).
double brute_force_root_cost(const std::vector<vec3>& p, const StructureOptions& o, const Bounds& box) {
  const size_t n = p.size() / 3;
  std::vector<Bounds> boxes(n);
  for (size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) boxes[t].grow(p[3 * t + k]);
  auto area = [](const Bounds& b) {
    const glm::dvec3 e = glm::dvec3(b.hi) - glm::dvec3(b.lo);
    return e.x * e.y + e.y * e.z + e.z * e.x;
  };
  double best = o.kd_intersection_cost * double(n);
  for (int a = 0; a < 3; ++a)
    for (const Bounds& cand : boxes)
      for (float s : {cand.lo[a], cand.hi[a]}) {
        if (!(box.lo[a] < s && s < box.hi[a])) continue;
        uint32_t nl = 0, nr = 0;
        for (const Bounds& b : boxes) {
          nl += b.lo[a] < s || (b.lo[a] == s && b.hi[a] == s);
          nr += b.hi[a] > s;
        }
        Bounds l = box, r = box;
        l.hi[a] = s;
        r.lo[a] = s;
        double c = o.kd_traversal_cost + o.kd_intersection_cost * (area(l) * nl + area(r) * nr) / area(box);
        if (nl == 0 || nr == 0) c *= 1.0 - o.kd_empty_bonus;
        best = std::min(best, c);
      }
  return best;
}

double root_split_cost(const KdTree& t, const std::vector<vec3>& p, const StructureOptions& o) {
  const gpu::KdNode& root = t.nodes[0];
  if (kd_is_leaf(root)) return o.kd_intersection_cost * double(p.size() / 3);
  const int a = int(kd_axis(root));
  const float s = kd_split(root);
  uint32_t nl = 0, nr = 0;
  for (size_t i = 0; i < p.size() / 3; ++i) {
    Bounds b;
    for (int k = 0; k < 3; ++k) b.grow(p[3 * i + k]);
    nl += b.lo[a] < s || (b.lo[a] == s && b.hi[a] == s);
    nr += b.hi[a] > s;
  }
  Bounds l = t.box, r = t.box;
  l.hi[a] = s;
  r.lo[a] = s;
  auto area = [](const Bounds& b) {
    const glm::dvec3 e = glm::dvec3(b.hi) - glm::dvec3(b.lo);
    return e.x * e.y + e.y * e.z + e.z * e.x;
  };
  double c = o.kd_traversal_cost + o.kd_intersection_cost * (area(l) * nl + area(r) * nr) / area(t.box);
  if (nl == 0 || nr == 0) c *= 1.0 - o.kd_empty_bonus;
  return c;
}

TEST(StructureKdTree, TheEventSweepFindsTheBruteForceSahSplit) {
  StructureOptions o;
  for (uint32_t seed : {1u, 2u, 3u}) {
    std::vector<vec3> p = test::random_triangles(300, seed, 0.4f);
    // Planar triangles (axis-aligned) and duplicates: events of every type at shared positions.
    for (int i = 0; i < 20; ++i) {
      const float x = 0.05f * float(i % 7) - 0.2f;
      p.insert(p.end(), {{x, -0.5f, -0.5f}, {x, 0.5f, -0.5f}, {x, 0.0f, 0.5f}});
    }
    const KdTree t = build_kdtree(p, o);
    const double expected = brute_force_root_cost(p, o, t.box);
    EXPECT_NEAR(root_split_cost(t, p, o), expected, 1e-9 * expected) << "seed " << seed;
    const auto problems = validate_kdtree(t, p);
    ASSERT_TRUE(problems.empty()) << problems.front();
  }
}

TEST(StructureKdTree, TheEmptySpaceBonusCutsOffEmptySpace) {
  // A cluster in one corner of a box made large by one far triangle: the
  // first splits cut the empty space away (a side with no triangles).
  std::vector<vec3> p = test::random_triangles(200, 5, 0.05f);
  p.insert(p.end(), {{20, 20, 20}, {20.1f, 20, 20}, {20, 20.1f, 20}});
  StructureOptions o;
  const KdTree t = build_kdtree(p, o);
  ASSERT_FALSE(kd_is_leaf(t.nodes[0]));
  EXPECT_GT(t.empty_leaves, 0u);
  ASSERT_TRUE(validate_kdtree(t, p).empty());
}

TEST(StructureKdTree, SplitClippingKeepsStraddlersOutOfCellsTheyMiss) {
  // One long diagonal triangle through many small ones: with clipping it is
  // referenced only by leaves it enters (the validator's check), and fewer
  // times than there are leaves its box touches.
  std::vector<vec3> p;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const vec3 c(float(i), float(j), 0.0f);
      p.insert(p.end(), {c, c + vec3(0.2f, 0, 0), c + vec3(0, 0.2f, 0.2f)});
    }
  p.insert(p.end(), {{0, 0, -1}, {10, 10, -1}, {10, 10, 1}});
  const KdTree t = build_kdtree(p);
  ASSERT_TRUE(validate_kdtree(t, p).empty());
  const uint32_t diagonal = uint32_t(p.size() / 3 - 1);
  uint32_t refs = 0;
  for (uint32_t r : t.refs) refs += r == diagonal;
  EXPECT_GT(refs, 1u);
  EXPECT_LT(refs, t.leaves);
}

TEST(StructureKdTree, DegenerateInputsBuildValidTrees) {
  StructureOptions o;
  std::vector<vec3> copies;
  for (int i = 0; i < 10000; ++i) copies.insert(copies.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  for (const std::vector<vec3>& p :
       {copies, test::split_square(500, 3), std::vector<vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, std::vector<vec3>{}}) {
    const KdTree t = build_kdtree(p, o);
    const auto problems = validate_kdtree(t, p);
    EXPECT_TRUE(problems.empty()) << problems.front();
    EXPECT_LE(t.max_depth, gpu::KD_MAX_DEPTH);
    const Octree oc = build_octree(p, o);
    const auto oproblems = validate_octree(oc, p);
    EXPECT_TRUE(oproblems.empty()) << oproblems.front();
  }
}

TEST(StructureKdTree, ValidatorsCatchAMissingReferenceAndABadRope) {
  const std::vector<vec3> p = test::random_triangles(800, 9, 0.3f);
  KdTree t = build_kdtree(p);
  ASSERT_TRUE(validate_kdtree(t, p).empty());
  std::vector<gpu::KdRopeNode> ropes = build_kd_ropes(t);
  ASSERT_TRUE(validate_kd_ropes(t, ropes).empty());
  // A rope to the root (whose cell does not start at the face) is wrong.
  for (size_t i = 0; i < ropes.size(); ++i)
    if (kd_is_leaf(t.nodes[i]) && ropes[i].ropes.y != gpu::KD_ROPE_NONE && ropes[i].ropes.y != 0) {
      ropes[i].ropes.y = 0;
      break;
    }
  EXPECT_FALSE(validate_kd_ropes(t, ropes).empty());
  for (gpu::KdNode& n : t.nodes)
    if (kd_is_leaf(n) && kd_count(n) > 1) {
      n.word = gpu::KD_LEAF | ((kd_count(n) - 1) << 2);
      break;
    }
  EXPECT_FALSE(validate_kdtree(t, p).empty());
}

TEST(StructureOctree, PolicyDepthAndValidator) {
  const std::vector<vec3> p = test::random_triangles(3000, 4, 0.1f);
  StructureOptions o;
  o.leaf_size = 8;
  o.octree_depth = 6;
  Octree t = build_octree(p, o);
  ASSERT_TRUE(validate_octree(t, p).empty());
  EXPECT_LE(t.max_depth, 6u);
  EXPECT_GT(t.leaves, 64u);
  // A leaf that loses its last reference.
  for (gpu::OctNode& n : t.nodes)
    if (!(n.word & gpu::OCT_INTERNAL) && n.word > 1) {
      n.word--;
      break;
    }
  EXPECT_FALSE(validate_octree(t, p).empty());
}

TEST(StructureScenes, TheTeapotInAStadium) {
  const Scene s = make_procedural_scene("procedural:stadium:20000");
  EXPECT_GE(s.triangle_count(), 20000u);
  EXPECT_LE(s.triangle_count(), 23000u);
  const Bounds b = s.bounds();
  EXPECT_GT(b.extent().x, 1900.0f);
  // The grid puts the object's triangles in a handful of cells.
  const Grid g = build_grid(s.positions, 2.0f);
  uint32_t largest = 0;
  for (const gpu::GridCell& c : g.cells) largest = std::max(largest, c.count);
  EXPECT_GT(largest, 2000u);
  ASSERT_TRUE(validate_grid(g, s.positions).empty());
  EXPECT_THROW(make_procedural_scene("procedural:stadium:0"), Error);
}

}  // namespace
}  // namespace vkrt
