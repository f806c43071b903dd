// Every acceleration structure (none, grid, octree, k-d tree with a stack
// and with ropes) traced on the GPU, ray by ray against the
// double-precision reference: zero false misses, false hits and wrong
// primitives (ties only), on procedural:spheres, the teapot in a stadium, a
// single huge triangle, the shared scenes, and the hard cases of the cells'
// faces (hits on split planes and cell faces, rays in them, +-0 directions,
// flat scenes).
#include <random>

#include <gtest/gtest.h>

#include "scene/load_scene.hpp"
#include "scene/procedural.hpp"
#include "structure_helpers.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using glm::vec3;
using test::cell_structures;
using test::expect_exact_structure;

std::vector<Ray> camera_and_random_rays(const std::vector<vec3>& p, uint32_t side, uint32_t random, uint32_t seed) {
  const Bounds b = test::bounds_of(p);
  std::vector<Ray> rays = test::camera_rays(b, side, side);
  const auto r = test::random_rays(b, random, seed);
  rays.insert(rays.end(), r.begin(), r.end());
  return rays;
}

class StructureTrace : public testing::TestWithParam<Accel> {};

std::string kind_test_name(const testing::TestParamInfo<Accel>& info) {
  std::string n = accel_name(info.param);
  for (char& c : n)
    if (c == '-') c = '_';
  return n;
}

TEST_P(StructureTrace, RandomTriangles) {
  const std::vector<vec3> p = test::random_triangles(3000, 8, 0.2f);
  expect_exact_structure(p, camera_and_random_rays(p, 64, 4096, 2), GetParam());
}

TEST_P(StructureTrace, ProceduralSpheres) {
  const Scene s = make_procedural_scene("procedural:spheres:20000");
  expect_exact_structure(s.positions, camera_and_random_rays(s.positions, 64, 4096, 3), GetParam());
}

TEST_P(StructureTrace, TeapotInAStadium) {
  const Scene s = make_procedural_scene("procedural:stadium:20000");
  std::vector<Ray> rays = camera_and_random_rays(s.positions, 48, 2048, 4);
  // And rays at the object from around it.
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < 4096; ++i) {
    const vec3 o = vec3(0, 1, 0) + 5.0f * glm::normalize(vec3(u(rng), u(rng), u(rng)) + vec3(0, 0, 1e-3f));
    const vec3 target = vec3(0, 1, 0) + 1.2f * vec3(u(rng), u(rng), u(rng));
    rays.push_back({glm::vec4(o, 0.0f), glm::vec4(target - o, INFINITY)});
  }
  expect_exact_structure(s.positions, rays, GetParam());
}

TEST_P(StructureTrace, OneHugeTriangleAmidSmallOnes) {
  // A triangle spanning the whole scene (every grid cell, many leaves) over
  // small triangles that make the structures fine.
  std::vector<vec3> p = test::random_triangles(4000, 12, 0.05f);
  p.insert(p.end(), {{-1.5f, -1.5f, -0.3f}, {1.5f, -1.5f, 0.2f}, {0.0f, 1.5f, 0.4f}});
  expect_exact_structure(p, camera_and_random_rays(p, 64, 4096, 5), GetParam());
  const std::vector<vec3> alone = {{-1000, -1000, 0}, {1000, -1000, 0}, {0, 1000, 1}};
  expect_exact_structure(alone, camera_and_random_rays(alone, 32, 1024, 6), GetParam());
}

// Axis-aligned unit boxes on a 4 x 4 lattice: their faces lie on the grid's
// cell faces and on the k-d tree's and octree's split planes. Rays lie in
// those planes (direction components exactly 0 and -0) along every axis,
// pass through the lattice's edges, and hit faces exactly on the planes.
std::vector<vec3> box_lattice(vec3 offset) {
  std::vector<vec3> out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const vec3 lo = offset + vec3(float(i), float(j), 0.0f), hi = lo + vec3(1.0f);
      vec3 c[8];
      for (int k = 0; k < 8; ++k) c[k] = vec3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
      const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
      for (auto& f : faces) out.insert(out.end(), {c[f[0]], c[f[1]], c[f[2]], c[f[0]], c[f[2]], c[f[3]]});
    }
  return out;
}

TEST_P(StructureTrace, RaysOnCellFacesAndSplitPlanes) {
  for (float offset : {0.0f, 1e4f}) {
    SCOPED_TRACE(offset);
    const std::vector<vec3> p = box_lattice(vec3(offset));
    std::vector<Ray> rays = test::random_rays(test::bounds_of(p), 4096, 11);
    for (int i = 0; i <= 4; ++i)
      for (int k = 0; k <= 16; ++k)
        for (float zero : {0.0f, -0.0f}) {
          const float z = offset + float(k) / 16.0f, s = offset + float(i), q = offset + float(k) / 4.0f;
          rays.push_back({glm::vec4(offset - 1.0f, s, z, 0.0f), glm::vec4(1, zero, zero, INFINITY)});
          rays.push_back({glm::vec4(offset + 5.0f, s, z, 0.0f), glm::vec4(-1, zero, zero, INFINITY)});
          rays.push_back({glm::vec4(s, offset - 1.0f, z, 0.0f), glm::vec4(zero, 1, zero, INFINITY)});
          rays.push_back({glm::vec4(s, q, offset - 1.0f, 0.0f), glm::vec4(zero, zero, 1, INFINITY)});
          rays.push_back({glm::vec4(s, q, offset + 2.0f, 0.0f), glm::vec4(zero, zero, -1, INFINITY)});
          // Diagonals through the lattice's edges and corners.
          rays.push_back({glm::vec4(offset - 1.0f, offset - 1.0f, z, 0.0f), glm::vec4(1, 1, zero, INFINITY)});
          rays.push_back({glm::vec4(s, offset - 1.0f, offset - 1.0f, 0.0f), glm::vec4(zero, 1, 1, INFINITY)});
        }
    // Rays starting inside, on a face plane.
    for (int i = 0; i < 64; ++i)
      rays.push_back({glm::vec4(offset + 2.0f, offset + 0.5f + float(i) / 32.0f, offset + 0.5f, 0.0f),
                      glm::vec4(i % 2 ? 1.0f : -1.0f, 0.25f, 0.0f, INFINITY)});
    expect_exact_structure(p, rays, GetParam());
  }
}

TEST_P(StructureTrace, ThinCellsBetweenCloseParallelPlanes) {
  // Stacks of quads 1e-5 to 1e-3 apart, each in a plane z = const (planar
  // events, split planes on them, cells thinner than the rounding of t),
  // beside small random triangles, hit by oblique rays from both sides.
  std::vector<vec3> p = test::random_triangles(500, 21, 0.05f);
  for (float gap : {1e-5f, 1e-4f, 1e-3f})
    for (int k = 0; k < 16; ++k) {
      const float z = 2.0f + 10.0f * gap * float(gap > 1e-5f) + gap * float(k), x0 = gap == 1e-5f ? -1.0f : (gap == 1e-4f ? 0.0f : 1.0f);
      p.insert(p.end(), {{x0, -1, z}, {x0 + 1, -1, z}, {x0 + 1, 1, z}, {x0, -1, z}, {x0 + 1, 1, z}, {x0, 1, z}});
    }
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Ray> rays;
  for (int i = 0; i < 4096; ++i) {
    const vec3 target(1.5f * u(rng), 0.9f * u(rng), 2.0f);
    const vec3 from = target + vec3(u(rng), u(rng), i % 2 ? 3.0f : -3.0f);
    rays.push_back({glm::vec4(from, 0.0f), glm::vec4(target - from, INFINITY)});
  }
  expect_exact_structure(p, rays, GetParam());
}

TEST_P(StructureTrace, FlatScenesAndSharedEdges) {
  // The split square (many shared edges, a flat scene: one axis of zero
  // extent) with rays straight down: zero misses, and exact per ray.
  for (uint32_t points : {1u, 2000u}) {
    const std::vector<vec3> p = test::split_square(points, 42 + points);
    std::vector<Ray> rays;
    for (uint32_t y = 0; y < 128; ++y)
      for (uint32_t x = 0; x < 128; ++x)
        rays.push_back({glm::vec4((x + 0.5f) / 128, (y + 0.5f) / 128, 1.0f, 0.0f), glm::vec4(0, 0, -1, INFINITY)});
    std::vector<Hit> hits;
    expect_exact_structure(p, rays, GetParam(), {}, &hits);
    size_t misses = 0;
    for (const Hit& h : hits) misses += h.prim == gpu::HIT_NONE;
    EXPECT_EQ(misses, 0u);
  }
}

TEST_P(StructureTrace, TiesDegenerateNanAndTinyScenes) {
  // Four copies of a quad: ties go to the lower id.
  std::vector<vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}}, copies;
  for (int c = 0; c < 4; ++c) copies.insert(copies.end(), quad.begin(), quad.end());
  std::vector<Ray> down;
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j)
      down.push_back({glm::vec4((i + 0.5f) / 32, (j + 0.5f) / 32, 1.0f, 0.0f), glm::vec4(0, 0, -1, INFINITY)});
  std::vector<Hit> hits;
  expect_exact_structure(copies, down, GetParam(), {}, &hits);
  for (const Hit& h : hits) ASSERT_LE(h.prim, 1u);
  // Degenerate triangles never hit; NaN, inf and zero rays miss.
  const std::vector<vec3> degenerate = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}};
  expect_exact_structure(degenerate, down, GetParam(), {}, &hits);
  for (const Hit& h : hits) ASSERT_EQ(h.prim, gpu::HIT_NONE);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = INFINITY;
  const std::vector<Ray> bad = {{{nan, 0, 0, 0}, {0, 0, 1, inf}}, {{0, 0, -5, 0}, {nan, 0, 1, inf}},
                                {{0, 0, -5, nan}, {0, 0, 1, inf}}, {{0, 0, -5, 0}, {0, 0, 1, nan}},
                                {{inf, 0, 0, 0}, {0, 0, 1, inf}},  {{0, 0, -5, 0}, {0, 0, 0, inf}},
                                {{0, 0, -5, 0}, {-0.0f, -0.0f, 0, inf}}};
  expect_exact_structure(quad, bad, GetParam(), {}, &hits);
  for (const Hit& h : hits) ASSERT_EQ(h.prim, gpu::HIT_NONE);
  // Empty and one-triangle scenes.
  expect_exact_structure({}, down, GetParam(), {}, &hits);
  for (const Hit& h : hits) ASSERT_EQ(h.prim, gpu::HIT_NONE);
  expect_exact_structure(std::vector<vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, down, GetParam());
}

TEST_P(StructureTrace, FarFromTheOriginAndScaled) {
  const std::vector<vec3> base = test::random_triangles(2000, 9, 0.05f);
  for (auto [scale, offset] : {std::pair{1e-4f, 0.0f}, {1e4f, 0.0f}, {1.0f, 1e5f}}) {
    SCOPED_TRACE(testing::Message() << "scale " << scale << " offset " << offset);
    std::vector<vec3> p;
    for (vec3 v : base) p.push_back(v * scale + vec3(offset));
    expect_exact_structure(p, camera_and_random_rays(p, 48, 2048, 3), GetParam());
  }
}

// The GPU grid build (count, scan, scatter) gives the host build's grid:
// the same frame, cells (first, count) and references cell for cell (each
// cell's ids sorted: the scatter's order is the atomics').
TEST(StructureGridGpu, EqualsTheHostBuildCellForCell) {
  std::vector<vec3> huge = test::random_triangles(3000, 12, 0.05f);
  huge.insert(huge.end(), {{-1.5f, -1.5f, -0.3f}, {1.5f, -1.5f, 0.2f}, {0.0f, 1.5f, 0.4f}});
  const std::vector<std::vector<vec3>> inputs = {
      test::random_triangles(2001, 3, 0.2f), test::split_square(500, 7), make_procedural_scene("procedural:stadium:20000").positions,
      huge, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}};
  for (size_t k = 0; k < inputs.size(); ++k) {
    SCOPED_TRACE(testing::Message() << "input " << k);
    Scene scene;
    scene.positions = inputs[k];
    scene.material_ids.assign(scene.positions.size() / 3, 0);
    for (float lambda : {0.5f, 2.0f, 8.0f}) {
      StructureOptions o;
      o.grid_lambda = lambda;
      o.grid_on_gpu = true;
      const BuiltStructure built = build_structure(test::context(), scene, Accel::Grid, DEFAULT_BUILDER, o, true);
      EXPECT_EQ(built.stats.built_on, "gpu");
      const Grid host = build_grid(scene.positions, lambda);
      const Grid& gpu = *built.grid;
      ASSERT_EQ(gpu.res, host.res);
      EXPECT_EQ(gpu.lo, host.lo);
      EXPECT_EQ(gpu.cell_size, host.cell_size);
      ASSERT_EQ(gpu.cells.size(), host.cells.size());
      size_t differ = 0;
      for (size_t c = 0; c < host.cells.size(); ++c)
        differ += gpu.cells[c].first != host.cells[c].first || gpu.cells[c].count != host.cells[c].count;
      EXPECT_EQ(differ, 0u) << "cells differ";
      EXPECT_EQ(gpu.refs, host.refs);
      const auto problems = validate_grid(gpu, scene.positions);
      EXPECT_TRUE(problems.empty()) << problems.front();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Structures, StructureTrace, testing::ValuesIn(cell_structures()), kind_test_name);

// The shared scenes (up to 100k triangles; the brute force up to 20k), each structure.
struct SceneCase {
  test::SharedScene scene;
  Accel kind;
};
void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.scene.name << "/" << accel_name(c.kind); }

std::vector<SceneCase> scene_cases() {
  std::vector<SceneCase> out;
  for (const test::SharedScene& s : test::shared_scenes_or_placeholder())
    for (Accel k : cell_structures()) {
      if (s.triangles > 100000 || (k == Accel::None && s.triangles > 20000)) continue;
      out.push_back({s, k});
    }
  return out;
}

class StructureSharedScene : public testing::TestWithParam<SceneCase> {};

TEST_P(StructureSharedScene, AgreesWithReferencePerRay) {
  const SceneCase& c = GetParam();
  if (c.scene.path.empty()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  const Scene scene = load_scene(c.scene.path);
  expect_exact_structure(scene.positions, camera_and_random_rays(scene.positions, 64, 4096, 7), c.kind);
}

INSTANTIATE_TEST_SUITE_P(Scenes, StructureSharedScene, testing::ValuesIn(scene_cases()),
                         [](const testing::TestParamInfo<SceneCase>& info) {
                           std::string k = accel_name(info.param.kind);
                           for (char& ch : k)
                             if (ch == '-') ch = '_';
                           return info.param.scene.name + "_" + k;
                         });

}  // namespace
}  // namespace vkrt
