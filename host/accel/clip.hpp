// Split clipping (Havran 2000; Wald & Havran 2006): the box of the part of
// a triangle inside a cell, for the k-d tree and the octree, so that a
// triangle is referenced only by the cells it actually enters.
#pragma once
#include <optional>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vkrt {

// The triangle (v[0], v[1], v[2]) clipped to the closed box `cell` in double
// precision (Sutherland-Hodgman against its six planes); the box of what is
// left rounded outward to float and kept within `cell`. None when nothing is
// left (the triangle misses the cell).
std::optional<Bounds> clip_triangle_to_box(const glm::vec3* v, const Bounds& cell);

// The same clip's box in double, not rounded (the validators: whether a
// triangle enters a cell's interior, not merely touches its boundary).
struct ClipBox {
  glm::dvec3 lo, hi;
};
std::optional<ClipBox> clip_triangle_exact(const glm::vec3* v, const Bounds& cell);

// Whether the triangle enters the interior of `cell`: its clipped part (in
// double) overlaps the open cell on every axis where the cell has width, by
// more than the clip's rounding (2^-40 of the coordinates).
// A leaf with that cell must reference it (validate_kdtree, validate_octree).
bool triangle_enters_cell(const glm::vec3* v, const Bounds& cell);

}  // namespace vkrt
