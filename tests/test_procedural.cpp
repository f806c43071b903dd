// procedural: scene specs (host/scene/procedural.hpp).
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

TEST(Procedural, MalformedSpecsNameTheSpec) {
  for (const char* spec : {"procedural:cubes:10", "procedural:spheres:", "procedural:spheres:-5",
                           "procedural:spheres:0", "procedural:spheres:1000000000000", "procedural:spheres:12x"}) {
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
