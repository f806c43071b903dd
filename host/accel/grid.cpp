#include "accel/grid.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "check.hpp"

namespace vkrt {
namespace {

// The cells [first, last] on one axis that the closed interval [a, b]
// touches, by the grid's own planes.
void cell_range(const Grid& g, int axis, float a, float b, uint32_t& first, uint32_t& last) {
  const uint32_t n = g.res[axis];
  const float lo = g.lo[axis], size = g.cell_size[axis];
  auto guess = [&](float x) {
    const double c = std::floor((double(x) - lo) / size);
    return uint32_t(std::clamp(c, 0.0, double(n - 1)));
  };
  first = guess(a);
  // Cell i spans [plane(i), plane(i + 1)]: the first whose upper plane is >= a.
  while (first > 0 && grid_plane(lo, size, first) >= a) --first;
  while (first + 1 < n && grid_plane(lo, size, first + 1) < a) ++first;
  last = guess(b);
  while (last + 1 < n && grid_plane(lo, size, last + 1) <= b) ++last;
  while (last > first && grid_plane(lo, size, last) > b) --last;
}

}  // namespace

glm::vec3 Grid::hi() const {
  return {grid_plane(lo.x, cell_size.x, res.x), grid_plane(lo.y, cell_size.y, res.y),
          grid_plane(lo.z, cell_size.z, res.z)};
}

glm::uvec3 grid_resolution(const Bounds& box, uint64_t n, float lambda) {
  const glm::dvec3 e = glm::dvec3(box.extent());
  const double max_e = std::max(e.x, std::max(e.y, e.z));
  const double target = std::clamp(double(lambda) * double(n), 1.0, double(gpu::GRID_MAX_CELLS));
  glm::uvec3 res(1u);
  if (!(max_e > 0)) return res;
  // The axes still free; a flat or thin axis (one cell) leaves the others
  // the whole target: cells of edge k^-1, k = (target / prod e)^(1/d).
  bool free[3] = {true, true, true};
  for (int round = 0; round < 3; ++round) {
    double volume = 1, fixed_cells = 1;
    int d = 0;
    for (int a = 0; a < 3; ++a) {
      if (free[a] && e[a] > 0) volume *= e[a], ++d;
      else fixed_cells *= res[a];
    }
    if (d == 0) break;
    const double k = std::pow(target / fixed_cells / volume, 1.0 / d);
    bool changed = false;
    for (int a = 0; a < 3; ++a) {
      if (!free[a]) continue;
      const double c = e[a] * k;
      if (c < 1.0) {
        res[a] = 1;
        free[a] = false;
        changed = true;
      } else {
        res[a] = uint32_t(std::clamp(std::round(c), 1.0, 65536.0));
      }
    }
    if (!changed) break;
  }
  while (uint64_t(res.x) * res.y * res.z > gpu::GRID_MAX_CELLS)
    for (int a = 0; a < 3; ++a) res[a] = std::max(1u, res[a] - res[a] / 8 - 1);
  return res;
}

glm::vec3 grid_margin(const Grid& grid) {
  const glm::vec3 hi = grid.hi();
  const float scale = std::max({std::abs(grid.lo.x), std::abs(grid.lo.y), std::abs(grid.lo.z), std::abs(hi.x),
                                std::abs(hi.y), std::abs(hi.z)}) +
                      glm::length(hi - grid.lo);
  return glm::vec3(scale * 0x1p-18f);
}

Grid grid_frame(std::span<const glm::vec3> positions, float lambda) {
  CHECK_MSG(positions.size() % 3 == 0, "positions must hold 3 vertices per triangle");
  const size_t n = positions.size() / 3;
  Grid g;
  if (n == 0) return g;
  Bounds box;
  for (const glm::vec3& p : positions) box.grow(p);
  g.res = grid_resolution(box, n, lambda);
  g.lo = box.lo;
  // Cell sizes whose planes at res reach the box (rounded up until they do);
  // a flat axis gets a cell as wide as the largest extent (or 1).
  const glm::vec3 e = box.extent();
  const float max_e = std::max(e.x, std::max(e.y, e.z));
  for (int a = 0; a < 3; ++a) {
    float size = e[a] > 0 ? e[a] / float(g.res[a]) : (max_e > 0 ? max_e : 1.0f);
    if (!(size >= FLT_MIN)) size = FLT_MIN;
    while (grid_plane(g.lo[a], size, g.res[a]) < box.hi[a]) size = std::nextafter(size, INFINITY);
    g.cell_size[a] = size;
  }
  return g;
}

Grid build_grid(std::span<const glm::vec3> positions, float lambda) {
  const size_t n = positions.size() / 3;
  Grid g = grid_frame(positions, lambda);
  if (n == 0) return g;
  // Count, scan, scatter (the GPU build's three passes, on the host).
  const glm::vec3 margin = grid_margin(g);
  std::vector<glm::uvec3> first(n), last(n);
  g.cells.assign(g.cell_count(), gpu::GridCell{0, 0});
  for (size_t t = 0; t < n; ++t) {
    Bounds b;
    for (int k = 0; k < 3; ++k) b.grow(positions[3 * t + k]);
    for (int a = 0; a < 3; ++a) cell_range(g, a, b.lo[a] - margin[a], b.hi[a] + margin[a], first[t][a], last[t][a]);
    for (uint32_t z = first[t].z; z <= last[t].z; ++z)
      for (uint32_t y = first[t].y; y <= last[t].y; ++y)
        for (uint32_t x = first[t].x; x <= last[t].x; ++x) g.cells[(uint64_t(z) * g.res.y + y) * g.res.x + x].count++;
  }
  uint64_t total = 0;
  for (gpu::GridCell& c : g.cells) {
    c.first = uint32_t(total);
    total += c.count;
    if (total >= (1ull << 31))
      throw Error("grid: more than 2^31 triangle references (lower --grid-lambda)");
    c.count = 0;
  }
  g.refs.resize(total);
  for (size_t t = 0; t < n; ++t)
    for (uint32_t z = first[t].z; z <= last[t].z; ++z)
      for (uint32_t y = first[t].y; y <= last[t].y; ++y)
        for (uint32_t x = first[t].x; x <= last[t].x; ++x) {
          gpu::GridCell& c = g.cells[(uint64_t(z) * g.res.y + y) * g.res.x + x];
          g.refs[c.first + c.count++] = uint32_t(t);
        }
  return g;
}

std::vector<std::string> validate_grid(const Grid& g, std::span<const glm::vec3> positions) {
  std::vector<std::string> problems;
  auto fail = [&](const std::string& s) {
    if (problems.size() < 20) problems.push_back(s);
  };
  const size_t n = positions.size() / 3;
  if (n == 0) {
    if (!g.cells.empty() || !g.refs.empty()) fail("an empty scene with cells");
    return problems;
  }
  if (g.cells.size() != g.cell_count()) fail("cell count differs from res");
  for (size_t c = 0; c < g.cells.size(); ++c) {
    if (uint64_t(g.cells[c].first) + g.cells[c].count > g.refs.size()) {
      fail("cell " + std::to_string(c) + " beyond refs");
      continue;
    }
    // Increasing ids within a cell (so that a lookup can bisect; a repeat is an error).
    for (uint32_t i = 1; i < g.cells[c].count; ++i)
      if (g.refs[g.cells[c].first + i - 1] >= g.refs[g.cells[c].first + i])
        fail("cell " + std::to_string(c) + ": references not increasing (a repeat?)");
  }
  for (uint32_t r : g.refs)
    if (r >= n) fail("reference to triangle " + std::to_string(r) + " of " + std::to_string(n));
  if (!problems.empty()) return problems;
  const glm::vec3 hi = g.hi();
  for (size_t t = 0; t < n; ++t) {
    Bounds b;
    for (int k = 0; k < 3; ++k) b.grow(positions[3 * t + k]);
    for (int a = 0; a < 3; ++a)
      if (b.lo[a] < g.lo[a] || b.hi[a] > hi[a]) fail("triangle " + std::to_string(t) + " outside the grid");
    // Every cell the closed box touches, by the planes, found independently
    // of the builder's range search: a linear scan per axis.
    std::vector<uint32_t> axis_cells[3];
    for (int a = 0; a < 3; ++a)
      for (uint32_t i = 0; i < g.res[a]; ++i)
        if (grid_plane(g.lo[a], g.cell_size[a], i) <= b.hi[a] && grid_plane(g.lo[a], g.cell_size[a], i + 1) >= b.lo[a])
          axis_cells[a].push_back(i);
    for (uint32_t z : axis_cells[2])
      for (uint32_t y : axis_cells[1])
        for (uint32_t x : axis_cells[0]) {
          const gpu::GridCell& c = g.cells[(uint64_t(z) * g.res.y + y) * g.res.x + x];
          auto begin = g.refs.begin() + c.first, end = begin + c.count;
          if (!std::binary_search(begin, end, uint32_t(t)))
            fail("triangle " + std::to_string(t) + " missing from cell (" + std::to_string(x) + ", " +
                 std::to_string(y) + ", " + std::to_string(z) + ")");
        }
  }
  return problems;
}

}  // namespace vkrt
