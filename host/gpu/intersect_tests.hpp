// Which ray/triangle and ray/box tests the trace and render kernels run
// (shaders/shared/intersect_tests.h): the watertight and robust tests by
// default; Moller-Trumbore and the plain slab test to measure what the
// exact ones cost (`--tri-test`, `--box-test`, vkrt bench --numerics).
#pragma once
#include <array>
#include <string>

#include "vk/compute_pipeline.hpp"

namespace vkrt {

enum class TriangleTest { Watertight, Moller };
enum class BoxTest { Robust, Fast };

struct IntersectTests {
  TriangleTest triangle = TriangleTest::Watertight;
  BoxTest box = BoxTest::Robust;
  bool exact() const { return triangle == TriangleTest::Watertight && box == BoxTest::Robust; }
  bool operator==(const IntersectTests&) const = default;
  // The specialization constants that select them (INTERSECT_SPEC_*).
  std::array<SpecializationConstant, 2> constants() const;
};

std::string triangle_test_name(TriangleTest test);  // "watertight", "moller"
std::string box_test_name(BoxTest test);            // "robust", "fast"
// Throw vkrt::Error naming the option and the known names.
TriangleTest parse_triangle_test(const std::string& name);
BoxTest parse_box_test(const std::string& name);

}  // namespace vkrt
