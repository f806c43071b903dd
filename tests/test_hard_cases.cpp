// Numerical hard cases of ../shared/HARD_CASES.md for the GPU traversal,
// every builder: leaks through shared edges, far-from-origin geometry,
// scale invariance, degenerate triangles, NaN/inf rays, grazing rays on
// node planes, ties, empty and tiny scenes, deep trees.
#include <random>

#include <gtest/gtest.h>

#include "gpu/build_bvh.hpp"
#include "gpu/trace_pass.hpp"
#include "ref/numerics_cases.hpp"
#include "shading.h"
#include "test_support.hpp"
#include "trace_helpers.hpp"

namespace vkrt {
namespace {

using glm::vec3;

Scene scene_of(std::vector<vec3> positions) {
  Scene s;
  s.positions = std::move(positions);
  s.material_ids.assign(s.positions.size() / 3, 0);
  return s;
}

using test::BvhConfig;

// Builds `positions` with `config`'s builder, in its layout, and traces
// `rays` (closest hit, or any hit).
TraceResult trace_scene(const std::vector<vec3>& positions, BvhConfig config, const std::vector<Ray>& rays,
                        bool any_hit = false) {
  BuiltBvh built = test::build_config(scene_of(positions), config);
  return TracePass(test::context()).trace(built.gpu, rays, any_hit);
}

std::vector<Ray> rays_down_through_pixels(uint32_t res, vec3 offset = vec3(0)) {
  std::vector<Ray> rays;
  for (uint32_t y = 0; y < res; ++y)
    for (uint32_t x = 0; x < res; ++x)
      rays.push_back({glm::vec4(offset + vec3((x + 0.5f) / res, (y + 0.5f) / res, 1.0f), 0.0f),
                      glm::vec4(0, 0, -1, INFINITY)});
  return rays;
}

size_t count_misses(const std::vector<Hit>& hits) {
  size_t misses = 0;
  for (const Hit& h : hits) misses += h.prim == gpu::HIT_NONE;
  return misses;
}

TEST(HardCases, WatertightSplitSquareHasNoLeaks) {
  TracePass pass(test::context());
  for (uint32_t points : {1u, 100u, 2000u, 32767u}) {  // 4 to 65536 triangles
    Scene scene = scene_of(test::split_square(points, 42 + points));
    std::vector<Ray> rays = rays_down_through_pixels(256);
    for (BvhConfig b : test::all_bvh_configs()) {
      SCOPED_TRACE(b.name() + " with " + std::to_string(scene.triangle_count()) + " triangles");
      BuiltBvh built = test::build_config(scene, b);
      EXPECT_EQ(count_misses(pass.trace(built.gpu, rays, false).hits), 0u);
      EXPECT_EQ(count_misses(pass.trace(built.gpu, rays, true).hits), 0u);
    }
  }
}

TEST(HardCases, FarSphereFromInsideHasNoLeaks) {
  vec3 centre(148376.0f, 1234.0f, -223423.0f);
  Scene scene = scene_of(closed_sphere(centre, 100.0f, 64, 128));
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Ray> rays;
  for (int i = 0; i < 65536; ++i) {
    vec3 o = centre + 50.0f * vec3(u(rng), u(rng), u(rng));
    rays.push_back({glm::vec4(o, 0.0f), glm::vec4(u(rng), u(rng), u(rng), INFINITY)});
  }
  TracePass pass(test::context());
  for (BvhConfig b : test::all_bvh_configs()) {
    SCOPED_TRACE(b.name());
    BuiltBvh built = test::build_config(scene, b);
    EXPECT_EQ(count_misses(pass.trace(built.gpu, rays, false).hits), 0u);
  }
}

TEST(HardCases, ScaledAndTranslatedScenesAgreeWithReference) {
  std::vector<vec3> base = test::random_triangles(3000, 9, 0.05f);
  for (auto [scale, offset] : {std::pair{1e-4f, 0.0f}, {1e4f, 0.0f}, {1.0f, 1e5f}, {1e-4f, 1e5f}}) {
    std::vector<vec3> p;
    for (vec3 v : base) p.push_back(v * scale + vec3(offset));
    Bounds b;
    for (vec3 v : p) b.grow(v);
    std::vector<Ray> rays = test::camera_rays(b, 64, 64);
    auto random = test::random_rays(b, 4096, 3);
    rays.insert(rays.end(), random.begin(), random.end());
    const std::vector<RefHit> ref = trace_reference_bvh(p, rays);  // once for every builder
    for (BuilderKind k : all_builders()) {
      SCOPED_TRACE(builder_name(k) + " scale " + std::to_string(scale) + " offset " + std::to_string(offset));
      test::expect_exact_trace(p, rays, k, ref);
    }
  }
}

TEST(HardCases, DegenerateTrianglesNeverHit) {
  std::vector<vec3> p = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0},    // collinear
                         {0, 1, 0}, {0, 1, 0}, {0, 1, 0},    // one point
                         {0, 2, 0}, {1, 2, 0}, {1, 2, 0}};   // two coincident vertices
  std::vector<Ray> rays;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j)
      rays.push_back({glm::vec4(i * 0.05f, j * 0.05f, 1.0f, 0.0f), glm::vec4(0, 0, -1, INFINITY)});
  for (BvhConfig k : test::all_bvh_configs()) {
    SCOPED_TRACE(k.name());
    EXPECT_EQ(count_misses(trace_scene(p, k, rays).hits), rays.size());
  }
}

TEST(HardCases, NanInfAndZeroRaysMissInBoundedTime) {
  std::vector<vec3> p = test::random_triangles(2000, 4);
  p.insert(p.end(), {{-3, -3, 0}, {3, -3, 0}, {0, 3, 0}});  // covers the rays' line at z = 0
  Scene scene = scene_of(p);
  float nan = std::numeric_limits<float>::quiet_NaN(), inf = INFINITY;
  std::vector<Ray> rays = {
      {{nan, 0, 0, 0}, {0, 0, 1, inf}}, {{0, 0, -5, 0}, {nan, 0, 1, inf}}, {{0, 0, -5, nan}, {0, 0, 1, inf}},
      {{0, 0, -5, 0}, {0, 0, 1, nan}},  {{inf, 0, 0, 0}, {0, 0, 1, inf}},  {{0, 0, -5, 0}, {inf, 0, 1, inf}},
      {{0, 0, -5, 0}, {0, 0, 0, inf}},  {{0, 0, -5, 0}, {-0.0f, -0.0f, 0, inf}},
      {{0, 0, 5, -inf}, {0, 0, 1, inf}},  // tmin = -inf: a miss even with triangles behind the origin
      {{0, 0, 5, inf}, {0, 0, -1, inf}}};
  TracePass pass(test::context());
  for (BvhConfig k : test::all_bvh_configs()) {
    SCOPED_TRACE(k.name());
    BuiltBvh built = test::build_config(scene, k);
    EXPECT_EQ(count_misses(pass.trace(built.gpu, rays, false).hits), rays.size());
    EXPECT_EQ(count_misses(pass.trace(built.gpu, rays, true).hits), rays.size());
  }
}

TEST(HardCases, GrazingRaysOnNodePlanesDoNotSkipSubtrees) {
  for (float offset : {0.0f, 1e4f, 1e5f}) {
    std::vector<vec3> p = cube_grid(vec3(offset));  // faces on node planes
    Bounds b;
    for (vec3 v : p) b.grow(v);
    std::vector<Ray> rays = test::random_rays(b, 8192, 11);
    // Rays in the planes of the box faces, along x and y.
    for (int i = 0; i <= 4; ++i)
      for (int k = 0; k <= 16; ++k) {
        float z = offset + k / 16.0f, s = offset + float(i);
        rays.push_back({glm::vec4(offset - 1.0f, s, z, 0.0f), glm::vec4(1, 0, 0, INFINITY)});
        rays.push_back({glm::vec4(s, offset - 1.0f, z, 0.0f), glm::vec4(0, 1, 0, INFINITY)});
        rays.push_back({glm::vec4(s, offset + k / 4.0f, offset - 1.0f, 0.0f), glm::vec4(0, 0, 1, INFINITY)});
      }
    const std::vector<RefHit> ref = trace_reference_bvh(p, rays);  // once for every builder
    for (BuilderKind k : all_builders()) {
      SCOPED_TRACE(builder_name(k) + " offset " + std::to_string(offset));
      test::expect_exact_trace(p, rays, k, ref);
    }
  }
}

TEST(HardCases, TiesGoToTheLowerPrimitiveId) {
  // Four copies of the same quad: every hit is a tie between copies.
  std::vector<vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::vector<vec3> p;
  for (int c = 0; c < 4; ++c) p.insert(p.end(), quad.begin(), quad.end());
  std::vector<Ray> rays = rays_down_through_pixels(32);
  for (BvhConfig k : test::all_bvh_configs()) {
    SCOPED_TRACE(k.name());
    auto hits = trace_scene(p, k, rays).hits;
    for (size_t i = 0; i < rays.size(); ++i) ASSERT_LE(hits[i].prim, 1u) << "ray " << i;
  }
}

TEST(HardCases, TiesOnASharedEdgeGoToTheLowerIdWhateverTheVisitOrder) {
  // Two triangles in z = 0 sharing the edge x = 0.5; rays straight down
  // through the edge hit both at exactly t = 1. Every builder puts the one
  // with the lower centroid x, id 1, in the first child slot, so it is
  // found first: the tie rule must still pick id 0.
  std::vector<vec3> p = {{0.5f, 0, 0}, {1, 0, 0}, {0.5f, 1, 0},   // id 0, x >= 0.5
                         {0, 0, 0}, {0.5f, 0, 0}, {0.5f, 1, 0}};  // id 1, x <= 0.5
  std::vector<Ray> rays;
  for (int i = 1; i < 64; ++i)
    rays.push_back({glm::vec4(0.5f, i / 64.0f, 1.0f, 0.0f), glm::vec4(0, 0, -1, INFINITY)});
  for (BvhConfig k : test::all_bvh_configs()) {
    SCOPED_TRACE(k.name());
    auto hits = trace_scene(p, k, rays).hits;
    for (size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(hits[i].prim, 0u) << "ray " << i;
      ASSERT_EQ(hits[i].t, 1.0f) << "ray " << i;
    }
  }
}

TEST(HardCases, AxisParallelRaysInABoxFacePlaneEnterTheBox) {
  // Rays straight down at x = 0.5 (the box's max x) and x = 0 (its min x),
  // direction x exactly 0 (and -0): they touch the triangle only on its
  // edges, which the watertight test accepts, so the box must not be culled.
  std::vector<vec3> p = {{0, 0, 0}, {0.5f, 0, 0}, {0.5f, 1, 0}, {2, 2, 2}, {3, 2, 2}, {2, 3, 2}};
  std::vector<Ray> rays;
  for (int i = 1; i < 32; ++i)
    for (float dx : {0.0f, -0.0f}) {
      float y = i / 32.0f;
      rays.push_back({glm::vec4(0.5f, y, 1.0f, 0.0f), glm::vec4(dx, 0, -1, INFINITY)});
      rays.push_back({glm::vec4(0.0f, 0.0f, 1.0f, 0.0f), glm::vec4(dx, -0.0f, -1, INFINITY)});  // the vertex at lo
    }
  for (BvhConfig k : test::all_bvh_configs()) {
    SCOPED_TRACE(k.name());
    auto hits = trace_scene(p, k, rays).hits;
    for (size_t i = 0; i < rays.size(); ++i) ASSERT_EQ(hits[i].prim, 0u) << "ray " << i;
  }
}

TEST(HardCases, EmptyAndSingleTriangleScenes) {
  std::vector<Ray> rays = rays_down_through_pixels(16);
  TracePass pass(test::context());
  for (BvhConfig k : test::all_bvh_configs()) {
    SCOPED_TRACE(k.name());
    BuiltBvh empty = test::build_config(scene_of({}), k);
    EXPECT_EQ(empty.gpu.node_count, 0u);
    EXPECT_EQ(count_misses(pass.trace(empty.gpu, rays, false).hits), rays.size());
    std::vector<vec3> one = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    if (k.layout == Accel::Bvh2) test::expect_exact_trace(one, rays, k.builder);  // every layout
  }
}

TEST(HardCases, HundredThousandCopiesOfOneTriangle) {
  std::vector<vec3> p;
  for (int i = 0; i < 100000; ++i) p.insert(p.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  std::vector<Ray> rays = rays_down_through_pixels(16);
  for (BvhConfig k : test::all_bvh_configs()) {
    SCOPED_TRACE(k.name());
    TraceResult r = trace_scene(p, k, rays);
    EXPECT_EQ(r.stats.stack_overflows, 0u);
    for (size_t i = 0; i < rays.size(); ++i) {
      bool inside = rays[i].origin_tmin.x + rays[i].origin_tmin.y <= 1.0f;  // edges are inside
      ASSERT_EQ(r.hits[i].prim, inside ? 0u : gpu::HIT_NONE) << "ray " << i;
    }
  }
}

}  // namespace
}  // namespace vkrt

namespace vkrt {
namespace {

// HARD_CASES.md, self-intersection: rays leaving a plane from points offset
// with Wächter & Binder's method (shading.h, as the render pass does) never
// re-hit it, and still hit a parallel plane 1e-2 ... 1e-4 above: flat and
// tilted at the origin, flat at (1e5, 1e5, 0) (z stays near 0, where the
// offset is absolute and tiny). A tilted plane at (1e5, 1e5, 0) gets offsets
// of 256 ulps per coordinate (~0.16 along the normal: the method's price far
// from the origin), so there the parallel plane is 0.5 above.
TEST(HardCases, OffsetRaysLeaveTheirSurfaceAndHitACloseParallelOne) {
  for (vec3 origin : {vec3(0.0f), vec3(1e5f, 1e5f, 0.0f)})
    for (float tilt : {0.0f, 0.3f}) {
      bool far_tilted = origin.x != 0.0f && tilt != 0.0f;
      for (float gap : far_tilted ? std::vector<float>{0.5f} : std::vector<float>{1e-2f, 1e-3f, 1e-4f}) {
        SCOPED_TRACE(testing::Message() << "origin " << origin.x << " gap " << gap << " tilt " << tilt);
        // Lower plane through `origin` with normal n; upper plane `gap` above along n.
        vec3 n = glm::normalize(vec3(tilt, 0.0f, 1.0f));
        vec3 t = glm::normalize(glm::cross(n, vec3(0, 1, 0))), b = glm::cross(n, t);
        auto quad = [&](vec3 c) {
          vec3 p0 = c - 4.0f * t - 4.0f * b, p1 = c + 4.0f * t - 4.0f * b, p2 = c + 4.0f * t + 4.0f * b,
               p3 = c - 4.0f * t + 4.0f * b;
          return std::vector<vec3>{p0, p1, p2, p0, p2, p3};
        };
        std::vector<vec3> lower = quad(origin), both = lower, upper = quad(origin + gap * n);
        both.insert(both.end(), upper.begin(), upper.end());
        // Hit points on the lower plane from rays straight down onto it, then
        // offset rays up along n and at a slant.
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> uni(0.05f, 0.95f);
        std::vector<Ray> rays;
        const vec3* v = lower.data();
        for (int i = 0; i < 512; ++i) {
          float u = uni(rng) * 0.5f, w = uni(rng) * 0.5f;
          vec3 p = gpu::offset_ray(gpu::hit_point(v[0], v[1], v[2], u, w), n);
          vec3 dir = i % 2 ? n : glm::normalize(n + 0.7f * t);
          rays.push_back({glm::vec4(p, 0.0f), glm::vec4(dir, INFINITY)});
        }
        EXPECT_EQ(count_misses(trace_scene(lower, {DEFAULT_BUILDER, DEFAULT_ACCEL}, rays).hits), rays.size())
            << "offset rays re-hit their own plane";
        std::vector<Hit> hits = trace_scene(both, {DEFAULT_BUILDER, DEFAULT_ACCEL}, rays).hits;
        for (size_t i = 0; i < hits.size(); ++i) {
          ASSERT_NE(hits[i].prim, gpu::HIT_NONE) << "ray " << i << " missed the plane " << gap << " above";
          ASSERT_GE(hits[i].prim, 2u) << "ray " << i << " hit its own plane";
        }
      }
    }
}

}  // namespace
}  // namespace vkrt
