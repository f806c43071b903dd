// The double-precision reference (host/ref): hand-made cases, the hit
// comparison categories, and the BVH-culled reference against brute force.
#include <random>

#include <gtest/gtest.h>

#include "ref/brute_force.hpp"
#include "scene/gltf_loader.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using glm::vec3;

Ray make_ray(vec3 o, vec3 d, float tmin = 0.0f, float tmax = INFINITY) {
  return {glm::vec4(o, tmin), glm::vec4(d, tmax)};
}

// --- The reference on hand-made cases -----------------------------------------------
const vec3 kDown(0, 0, -1);

TEST(ReferenceBruteForce, SharedEdgeAndVertexHitOneTriangle) {
  const std::vector<vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int k = 0; k <= 16; ++k) {  // down through the shared diagonal, vertices included
    const RefHit h = trace_reference(quad, make_ray(vec3(k / 16.0f, k / 16.0f, 1), kDown));
    ASSERT_EQ(h.prim, 0u) << k << ": on the edge both hit at t = 1 and the lower id wins";
    EXPECT_EQ(h.t, 1.0);
    EXPECT_EQ(h.margin, 0.0);
  }
  // Watertight: a square split into 4001 triangles, 64 x 64 rays, no leaks.
  const std::vector<vec3> split = test::split_square(2000, 5);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      ASSERT_NE(trace_reference(split, make_ray(vec3((x + 0.5f) / 64, (y + 0.5f) / 64, 1), kDown)).prim,
                gpu::HIT_NONE);
  for (size_t i = 0; i < split.size(); i += 19)  // through vertices
    ASSERT_NE(trace_reference(split, make_ray(split[i] + vec3(0, 0, 1), kDown)).prim, gpu::HIT_NONE);
}

TEST(ReferenceBruteForce, TieBrokenByLowerIdAndBarycentrics) {
  const std::vector<vec3> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  std::vector<vec3> p = test::random_triangles(5, 1, 0.01f);  // far from the ray
  for (auto& v : p) v += vec3(10);
  p.insert(p.begin() + 6, tri.begin(), tri.end());  // id 2
  p.insert(p.end(), tri.begin(), tri.end());        // id 6
  const RefHit h = trace_reference(p, make_ray(vec3(0.25f, 0.5f, 2), kDown));
  EXPECT_EQ(h.prim, 2u);
  EXPECT_DOUBLE_EQ(h.t, 2.0);
  EXPECT_DOUBLE_EQ(h.u, 0.25);  // barycentric of v1
  EXPECT_DOUBLE_EQ(h.v, 0.5);   // barycentric of v2
  EXPECT_DOUBLE_EQ(h.margin, 0.25);
}

TEST(ReferenceBruteForce, DegenerateTrianglesNeverHit) {
  const std::vector<vec3> p = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0},      // a point
                               {-1, 0, 0}, {1, 0, 0}, {0, 0, 0},     // collinear
                               {0, 0, 0}, {0, 0, 0}, {1, 1, 0},      // two equal vertices
                               {-1, -1, -1}, {1, -1, -1}, {0, 1, -1}};  // behind them
  for (const vec3 o : {vec3(0, 0, 1), vec3(0.25f, 0.25f, 1)}) EXPECT_EQ(trace_reference(p, make_ray(o, kDown)).prim, 3u);
  EXPECT_EQ(trace_reference(p, make_ray(vec3(-2, 0, 0), vec3(1, 0, 0))).prim, gpu::HIT_NONE);  // along the line
}

TEST(ReferenceBruteForce, NonFiniteRaysMissAndTRangeIsInclusive) {
  const std::vector<vec3> p = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  const vec3 o(0, 0, 2);
  EXPECT_EQ(trace_reference(p, make_ray(o, kDown)).prim, 0u);
  for (const Ray& r : {make_ray(vec3(NAN, 0, 2), kDown), make_ray(o, vec3(0, NAN, -1)),
                       make_ray(vec3(INFINITY, 0, 2), kDown), make_ray(o, vec3(0, 0, -INFINITY)),
                       make_ray(o, vec3(0)), make_ray(o, kDown, NAN), make_ray(o, kDown, 0, NAN)})
    EXPECT_EQ(trace_reference(p, r).prim, gpu::HIT_NONE);
  EXPECT_EQ(trace_reference(p, make_ray(o, kDown, 0, 2.0f)).prim, 0u);                       // t == tmax
  EXPECT_EQ(trace_reference(p, make_ray(o, kDown, 2.0f)).prim, 0u);                          // t == tmin
  EXPECT_EQ(trace_reference(p, make_ray(o, kDown, 0, std::nextafter(2.0f, 0.0f))).prim, gpu::HIT_NONE);
  EXPECT_EQ(trace_reference(p, make_ray(o, kDown, std::nextafter(2.0f, 3.0f))).prim, gpu::HIT_NONE);
  EXPECT_EQ(trace_reference(p, make_ray(o, 0.5f * kDown)).t, 4.0);  // t in units of the direction
}

TEST(ReferenceCompare, Categories) {
  const std::vector<vec3> p = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0},     // 0 at z = 0
                               {-1, -1, 0}, {1, -1, 0}, {0, 1, 0},     // 1, the same
                               {-1, -1, -1}, {1, -1, -1}, {0, 1, -1},  // 2 behind
                               {5, 5, 0}, {6, 5, 0}, {5, 6, 0}};       // 3 off to the side
  const Ray r = make_ray(vec3(0, 0, 1), kDown);
  const RefHit ref = trace_reference(p, r), none;
  ASSERT_EQ(ref.prim, 0u);
  RefHit edge = ref;
  edge.margin = 0;
  HitComparison c;
  compare_hit(p, r, {1.0f, 0, 0.25f, 0.25f}, ref, c);            // agree
  compare_hit(p, r, {INFINITY, gpu::HIT_NONE, 0, 0}, none, c);    // agree (both miss)
  compare_hit(p, r, {1.0f, 1, 0.25f, 0.25f}, ref, c);            // tie
  compare_hit(p, r, {INFINITY, gpu::HIT_NONE, 0, 0}, ref, c);     // false miss
  compare_hit(p, r, {INFINITY, gpu::HIT_NONE, 0, 0}, edge, c);    // edge ambiguous
  compare_hit(p, r, {1.0f, 3, 0.1f, 0.1f}, none, c);             // false hit
  compare_hit(p, r, {2.0f, 2, 0.25f, 0.25f}, ref, c);            // wrong prim
  EXPECT_EQ(c.rays, 7u);
  EXPECT_EQ(c.agree, 2u);
  EXPECT_EQ(c.ties, 1u);
  EXPECT_EQ(c.false_miss, 1u);
  EXPECT_EQ(c.edge_ambiguous, 1u);
  EXPECT_EQ(c.false_hit, 1u);
  EXPECT_EQ(c.wrong_prim, 1u);
  EXPECT_FALSE(c.exact());
  EXPECT_NE(c.summary().find("wrong_prim=1"), std::string::npos) << c.summary();
}

// A graze decided by float rounding far from the origin is ambiguous, not a
// false hit: the bench's closeup ray 780315 on procedural:spheres:500000
// (1024², lbvh) passes 3.3e-5 (barycentric) outside a 0.3-wide facet 222
// units away on the sphere's silhouette, where the float watertight test
// (rounding of v - o ~ 1e-5 units) says it clips the facet. The same miss
// by 1e-3 near the origin stays a false hit.
TEST(ReferenceCompare, EdgeToleranceGrowsWithDistanceOverTriangleSize) {
  const std::vector<vec3> facet = {{19.4808064f, 28.5520191f, 27.8166847f},
                                   {19.5101318f, 28.3715763f, 27.5461922f},
                                   {19.3677483f, 28.5520191f, 27.6051693f}};
  const Ray far{{50.0026588f, 97.7301483f, 239.67865f, 0.0f}, {-0.137188017f, -0.311347842f, -0.952939451f, INFINITY}};
  ASSERT_EQ(trace_reference(facet, far).prim, gpu::HIT_NONE);
  HitComparison graze;
  compare_hit(facet, far, {222.589355f, 0, 0.690446854f, 0.30948478f}, RefHit{}, graze);
  EXPECT_EQ(graze.edge_ambiguous, 1u) << graze.summary();
  // A 2e-5-wide facet of MetalRoughSpheres 0.01 from the origin (bench
  // primary ray 233640 at 512²): missed by 2.0e-5, hit by the float test.
  const std::vector<vec3> tiny = {{0.00114955904f, -0.000698051474f, 4.39762559e-20f},
                                  {0.00114811712f, -0.00071870425f, 4.85620936e-20f},
                                  {0.0011589356f, -0.000718017574f, 4.84096274e-20f}};
  const Ray close{{0.00277612312f, 0.00567289582f, 0.0102242976f, 0.0f},
                  {-0.141576901f, -0.557262778f, -0.891460657f, INFINITY}};
  ASSERT_EQ(trace_reference(tiny, close).prim, gpu::HIT_NONE);
  HitComparison small;
  compare_hit(tiny, close, {0.0114691518f, 0, 0.608166516f, 0.391832441f}, RefHit{}, small);
  EXPECT_EQ(small.edge_ambiguous, 1u) << small.summary();
  // A sliver (1 x 1e-4) 10 units away, missed by the GPU 1e-3 inside its
  // short edge: the rounding there is ~1e-6 over the sliver's long height,
  // so it is a false miss, not a graze (the sliver's small height matters
  // only for the barycentrics of its long edges).
  const std::vector<vec3> sliver = {{0, 0, 10}, {1, 0, 10}, {1, 1e-4f, 10}};
  const Ray inside{{0.999f, 0.5e-4f, 0.0f, 0.0f}, {0, 0, 1, INFINITY}};
  const RefHit sliver_hit = trace_reference(sliver, inside);
  ASSERT_EQ(sliver_hit.prim, 0u);
  HitComparison missed;
  compare_hit(sliver, inside, {INFINITY, gpu::HIT_NONE, 0, 0}, sliver_hit, missed);
  EXPECT_EQ(missed.false_miss, 1u) << missed.summary();
  // A unit triangle at the origin, a ray 1e-3 outside its hypotenuse from 1
  // unit away: rounding there is ~1e-7, so claiming a hit is a false hit.
  const std::vector<vec3> unit = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Ray near{{0.5005f, 0.5005f, 1.0f, 0.0f}, {0, 0, -1, INFINITY}};
  ASSERT_EQ(trace_reference(unit, near).prim, gpu::HIT_NONE);
  HitComparison wrong;
  compare_hit(unit, near, {1.0f, 0, 0.5005f, 0.5005f}, RefHit{}, wrong);
  EXPECT_EQ(wrong.false_hit, 1u) << wrong.summary();
}

// --- The BVH-accelerated reference equals brute force, ray by ray ----------------------
void expect_same_hits(const std::vector<vec3>& p, const std::vector<Ray>& rays, const std::string& what) {
  const std::vector<RefHit> brute = trace_reference_all(p, rays);
  const std::vector<RefHit> fast = trace_reference_bvh(p, rays);
  ASSERT_EQ(brute.size(), fast.size());
  size_t hits = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(fast[i].prim, brute[i].prim) << what << " ray " << i;
    if (brute[i].prim == gpu::HIT_NONE) continue;
    ++hits;
    ASSERT_EQ(fast[i].t, brute[i].t) << what << " ray " << i;
    ASSERT_EQ(fast[i].u, brute[i].u);
    ASSERT_EQ(fast[i].v, brute[i].v);
  }
  EXPECT_GT(hits, rays.size() / 20) << what << ": the rays should hit something";
}

TEST(ReferenceBvh, MatchesBruteForceOnRandomRays) {
  const std::vector<vec3> p = test::random_triangles(2001, 17);
  const std::vector<Ray> rays = test::random_rays(test::bounds_of(p), 10000, 2);
  expect_same_hits(p, rays, "random");
  const std::vector<RefHit> all = trace_reference_all(p, std::span(rays).first(200), 3);
  for (size_t i = 0; i < all.size(); ++i) {
    const RefHit one = trace_reference(p, rays[i]);
    ASSERT_TRUE(all[i].prim == one.prim && (one.prim == gpu::HIT_NONE || all[i].t == one.t)) << i;
  }
}

TEST(ReferenceBvh, MatchesBruteForceOnSharedEdgesNearAndFar) {
  for (const vec3 offset : {vec3(0), vec3(1e5f, -1e4f, 3e5f)}) {
    const std::vector<vec3> p = test::split_square(1000, 9, offset);
    std::vector<Ray> rays = test::random_rays(test::bounds_of(p), 5000, 4);
    for (size_t i = 0; i < p.size(); i += 3) {  // through vertices, and grazing along the plane
      rays.push_back(make_ray(p[i] + vec3(0, 0, 1), kDown));
      rays.push_back(make_ray(p[i] - vec3(1, 0, 0), vec3(1, 0, 0)));
    }
    expect_same_hits(p, rays, "split square at " + std::to_string(offset.x));
  }
}

TEST(ReferenceBvh, MatchesBruteForceOnBunny) {
  const std::string path = test::shared_scenes_dir() + "/stanford-bunny/stanford-bunny.glb";
  if (!test::shared_scenes_present()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  std::vector<vec3> p = load_gltf(path).positions;
  expect_same_hits(p, test::random_rays(test::bounds_of(p), 1000, 8), path);
}

}  // namespace
}  // namespace vkrt
