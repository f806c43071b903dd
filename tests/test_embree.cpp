// Embree 3 as the CPU reference of `vkrt bench` (host/ref/embree_reference):
// builds at every quality, traces on 1 and 2 threads and with packets of 8
// with identical hits, welds shared vertices,
// and agrees with the double-precision reference (Embree's default mode is
// not watertight: a few misses at edges are allowed, nothing else).
#include <gtest/gtest.h>

#include "ref/brute_force.hpp"
#include "test_support.hpp"
#ifdef VKRT_HAVE_EMBREE
#include "ref/embree_reference.hpp"
#endif

namespace vkrt {
namespace {

TEST(Embree, TraceAgreesWithReferenceOnOneAndTwoThreads) {
#ifndef VKRT_HAVE_EMBREE
  GTEST_SKIP() << "not built with Embree (Debian package libembree-dev)";
#else
  auto positions = test::random_triangles(5000, 3);
  const Bounds bounds = test::bounds_of(positions);
  std::vector<Ray> rays = test::camera_rays(bounds, 64, 48);
  for (const Ray& r : test::random_rays(bounds, 3000, 8)) rays.push_back(r);
  const std::vector<RefHit> ref = trace_reference_bvh(positions, rays);
  EmbreeReference embree(positions, 2);
  for (EmbreeQuality q : {EmbreeQuality::Low, EmbreeQuality::Medium, EmbreeQuality::High}) {
    SCOPED_TRACE(embree_quality_name(q));
    EXPECT_GT(embree.build(q), 0.0);
    for (bool any_hit : {false, true}) {
      double ms = 0;
      std::vector<Hit> one = embree.trace(rays, any_hit, 1, &ms);
      EXPECT_GT(ms, 0.0);
      std::vector<Hit> two = embree.trace(rays, any_hit, 2, &ms);
      std::vector<Hit> packets = embree.trace(rays, any_hit, 2, &ms, EmbreeApi::Packet8);
      ASSERT_EQ(one.size(), rays.size());
      ASSERT_EQ(packets.size(), rays.size());
      HitComparison cmp;
      for (size_t i = 0; i < rays.size(); ++i) {
        ASSERT_EQ(one[i].prim, two[i].prim) << "ray " << i;
        ASSERT_EQ(one[i].prim, packets[i].prim) << "ray " << i << " (packets of 8)";
        if (any_hit) compare_occlusion(positions, rays[i], one[i], ref[i], cmp);
        else compare_hit(positions, rays[i], one[i], ref[i], cmp);
      }
      EXPECT_EQ(cmp.false_hit, 0u) << cmp.summary();
      EXPECT_EQ(cmp.wrong_prim, 0u) << cmp.summary();
      EXPECT_LE(cmp.false_miss, rays.size() / 1000) << cmp.summary();
      EXPECT_GT(cmp.agree, rays.size() / 2) << cmp.summary();
    }
  }
#endif
}

TEST(Embree, SharedPositionsBecomeOneVertex) {
#ifndef VKRT_HAVE_EMBREE
  GTEST_SKIP() << "not built with Embree (Debian package libembree-dev)";
#else
  // Two triangles of a quad share two corners: 4 vertices, not 6.
  std::vector<glm::vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EmbreeReference embree(quad, 1);
  EXPECT_EQ(embree.vertex_count(), 4u);
  embree.build(EmbreeQuality::Medium);
  std::vector<Ray> rays = {{{0.75f, 0.25f, 1, 0}, {0, 0, -1, INFINITY}}, {{0.25f, 0.75f, 1, 0}, {0, 0, -1, INFINITY}}};
  std::vector<Hit> hits = embree.trace(rays, false, 1, nullptr);
  EXPECT_EQ(hits[0].prim, 0u);
  EXPECT_EQ(hits[1].prim, 1u);
#endif
}

}  // namespace
}  // namespace vkrt
