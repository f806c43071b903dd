// procedural: scene specs (host/scene/procedural.hpp).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "check.hpp"
#include "scene/procedural.hpp"

namespace vkrt {
namespace {

TEST(Procedural, SpheresHaveExactlyNTrianglesAndAreDeterministic) {
  Scene a = make_procedural_scene("procedural:spheres:10000");
  Scene b = make_procedural_scene("procedural:spheres:10000:1");
  Scene c = make_procedural_scene("procedural:spheres:10000:2");
  EXPECT_EQ(a.triangle_count(), 10000u);
  EXPECT_EQ(a.material_ids.size(), 10000u);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_NE(a.positions, c.positions);
  Bounds box = a.bounds();
  EXPECT_GE(box.lo.x, -2.0f);
  EXPECT_LE(box.hi.x, 102.0f);
}

// The terrain faces the frontal camera: a height field over [0, 100]^2 in
// x-y, z within about +-10; exactly N triangles (odd N and N = 1 included),
// no degenerate triangle.
TEST(Procedural, TerrainHasExactlyNTrianglesAndFacesPlusZ) {
  for (uint32_t n : {1u, 7u, 20000u, 30001u}) {
    Scene a = make_procedural_scene("procedural:terrain:" + std::to_string(n));
    ASSERT_EQ(a.triangle_count(), n);
    EXPECT_EQ(a.material_ids.size(), n);
    EXPECT_EQ(a.positions, make_procedural_scene("procedural:terrain:" + std::to_string(n) + ":1").positions);
    for (uint32_t t = 0; t < n; ++t) {
      const glm::vec3* v = &a.positions[3 * size_t(t)];
      const glm::vec3 normal = glm::cross(v[1] - v[0], v[2] - v[0]);
      ASSERT_GT(std::fabs(normal.z), 0.0f) << "triangle " << t << " is degenerate or edge-on";
    }
  }
  Scene big = make_procedural_scene("procedural:terrain:20000");
  EXPECT_NE(big.positions, make_procedural_scene("procedural:terrain:20000:2").positions);
  const Bounds box = big.bounds();
  EXPECT_EQ(box.lo.x, 0.0f);
  EXPECT_EQ(box.hi.y, 100.0f);
  EXPECT_GT(box.hi.z - box.lo.z, 5.0f);
  EXPECT_LT(box.hi.z - box.lo.z, 40.0f);
}

TEST(Procedural, MalformedSpecsNameTheSpec) {
  for (const char* spec : {"procedural:cubes:10", "procedural:spheres:", "procedural:spheres:-5",
                           "procedural:spheres:0", "procedural:spheres:1000000000000", "procedural:spheres:12x",
                           "procedural:terrain:0", "procedural:terrain:1:2:3"}) {
    try {
      make_procedural_scene(spec);
      ADD_FAILURE() << spec << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(spec), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vkrt
