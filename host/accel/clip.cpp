#include "accel/clip.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vkrt {
namespace {

// Rounds a double down (up) to the nearest float not above (below) it.
float round_down(double x) {
  float f = float(x);
  return double(f) > x ? std::nextafter(f, -INFINITY) : f;
}
float round_up(double x) {
  float f = float(x);
  return double(f) < x ? std::nextafter(f, INFINITY) : f;
}

}  // namespace

std::optional<ClipBox> clip_triangle_exact(const glm::vec3* v, const Bounds& cell) {
  // At most 3 + 6 vertices after six planes.
  glm::dvec3 poly[16], next[16];
  int n = 3;
  for (int i = 0; i < 3; ++i) poly[i] = glm::dvec3(v[i]);
  for (int axis = 0; axis < 3 && n > 0; ++axis)
    for (int side = 0; side < 2 && n > 0; ++side) {
      const double plane = side == 0 ? cell.lo[axis] : cell.hi[axis];
      // Inside: on the cell's side of the plane (closed).
      auto dist = [&](const glm::dvec3& p) { return side == 0 ? p[axis] - plane : plane - p[axis]; };
      int m = 0;
      for (int i = 0; i < n; ++i) {
        const glm::dvec3& a = poly[i];
        const glm::dvec3& b = poly[(i + 1) % n];
        const double da = dist(a), db = dist(b);
        if (da >= 0) next[m++] = a;
        if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
          glm::dvec3 p = a + (b - a) * (da / (da - db));
          p[axis] = plane;  // exactly on the plane
          next[m++] = p;
        }
      }
      n = m;
      for (int i = 0; i < n; ++i) poly[i] = next[i];
    }
  if (n == 0) return std::nullopt;
  ClipBox box{glm::dvec3(INFINITY), glm::dvec3(-INFINITY)};
  for (int i = 0; i < n; ++i) {
    box.lo = glm::min(box.lo, poly[i]);
    box.hi = glm::max(box.hi, poly[i]);
  }
  return box;
}

std::optional<Bounds> clip_triangle_to_box(const glm::vec3* v, const Bounds& cell) {
  const std::optional<ClipBox> exact = clip_triangle_exact(v, cell);
  if (!exact) return std::nullopt;
  const glm::dvec3 lo = exact->lo, hi = exact->hi;
  Bounds b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = std::max(round_down(lo[a]), cell.lo[a]);
    b.hi[a] = std::min(round_up(hi[a]), cell.hi[a]);
    if (b.lo[a] > b.hi[a]) return std::nullopt;
  }
  return b;
}

bool triangle_enters_cell(const glm::vec3* v, const Bounds& cell) {
  const std::optional<ClipBox> b = clip_triangle_exact(v, cell);
  if (!b) return false;
  // By more than the double clip's own rounding (2^-40 of the coordinates'
  // size): a triangle through a cell's corner or edge only touches it.
  for (int a = 0; a < 3; ++a) {
    if (!(cell.lo[a] < cell.hi[a])) continue;
    const double tol = 0x1p-40 * std::max({std::abs(double(cell.lo[a])), std::abs(double(cell.hi[a])), 1e-30});
    if (!(b->lo[a] < double(cell.hi[a]) - tol && b->hi[a] > double(cell.lo[a]) + tol)) return false;
  }
  return true;
}

}  // namespace vkrt
