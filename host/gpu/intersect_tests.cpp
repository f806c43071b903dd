#include "gpu/intersect_tests.hpp"

#include "check.hpp"
#include "intersect_tests.h"
#include "util/nearest_name.hpp"

namespace vkrt {

std::array<SpecializationConstant, 2> IntersectTests::constants() const {
  return {SpecializationConstant{gpu::INTERSECT_SPEC_TRI_TEST,
                                 triangle == TriangleTest::Moller ? gpu::TRI_TEST_MOLLER : gpu::TRI_TEST_WATERTIGHT},
          SpecializationConstant{gpu::INTERSECT_SPEC_BOX_TEST,
                                 box == BoxTest::Fast ? gpu::BOX_TEST_FAST : gpu::BOX_TEST_ROBUST}};
}

std::string triangle_test_name(TriangleTest test) { return test == TriangleTest::Moller ? "moller" : "watertight"; }

std::string box_test_name(BoxTest test) { return test == BoxTest::Fast ? "fast" : "robust"; }

TriangleTest parse_triangle_test(const std::string& name) {
  if (name == "watertight") return TriangleTest::Watertight;
  if (name == "moller") return TriangleTest::Moller;
  throw Error("--tri-test: " + unknown_name_message("triangle test", name, {"watertight", "moller"}));
}

BoxTest parse_box_test(const std::string& name) {
  if (name == "robust") return BoxTest::Robust;
  if (name == "fast") return BoxTest::Fast;
  throw Error("--box-test: " + unknown_name_message("box test", name, {"robust", "fast"}));
}

}  // namespace vkrt
