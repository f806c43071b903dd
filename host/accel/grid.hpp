// The regular grid (docs/structures.md): the scene's box cut into
// res.x x res.y x res.z equal cells, about lambda x N of them with per-axis
// counts following the box's aspect; each triangle referenced by every cell
// its box (grown by a few ulps of the scene's size) touches, closed, so a
// triangle on a cell face is in both cells. Traced by 3D-DDA
// (shaders/lib/traverse_grid.glsl).
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.hpp"
#include "structures.h"

namespace vkrt {

struct Grid {
  glm::vec3 lo{0.0f};
  glm::vec3 cell_size{1.0f};
  glm::uvec3 res{0u};                 // (0, 0, 0): an empty scene
  std::vector<gpu::GridCell> cells;   // x fastest
  std::vector<uint32_t> refs;         // primitive ids, cell by cell
  uint64_t cell_count() const { return uint64_t(res.x) * res.y * res.z; }
  glm::vec3 hi() const;               // the planes at res
};

// The plane between cells i - 1 and i on an axis: lo + i * size, the
// product and the sum each rounded once, as the kernel computes it.
inline float grid_plane(float lo, float size, uint32_t i) {
  const float offset = float(i) * size;
  return lo + offset;
}

// The cell counts for n triangles in `box`: about lambda * n cells (at
// least one per axis, at most GRID_MAX_CELLS), per axis in proportion to the
// box's extent; a flat axis gets one cell.
glm::uvec3 grid_resolution(const Bounds& box, uint64_t n, float lambda);

// How far a triangle's box is grown before it is put into cells: a few ulps
// of the grid's size (so that a ray passing a cell corner within rounding
// finds it in either neighbour).
glm::vec3 grid_margin(const Grid& grid);

// The grid's frame (lo, cell_size, res) without its cells: what the host
// build and the GPU build (gpu/grid_build_pass.hpp) share.
Grid grid_frame(std::span<const glm::vec3> positions, float lambda);

// The host build: count, scan, scatter (triangles in increasing id order
// within a cell).
Grid build_grid(std::span<const glm::vec3> positions, float lambda);

// Every triangle referenced by every cell its box (closed, not grown)
// touches; cells' ranges inside refs; refs valid ids. Empty when valid.
std::vector<std::string> validate_grid(const Grid& grid, std::span<const glm::vec3> positions);

}  // namespace vkrt
