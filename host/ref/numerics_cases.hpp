// The numerical hard cases of ../shared/HARD_CASES.md as scenes with their
// rays, for `vkrt bench --numerics` (the exact and the fast traversal
// tests side by side) and for the tests of the traversal: shared edges and
// vertices, geometry far from the origin, boxes on node planes hit by
// grazing rays, axis-parallel rays in face planes.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ray.h"

namespace vkrt {

// The unit square at z = 0 (plus offset) as two triangles, then `points`
// random interior points, each splitting the triangle it falls in into 3 (as
// in the Vulkan CTS watertightness tests): 2 + 2 * points triangles with many
// shared edges and vertices.
std::vector<glm::vec3> split_square(uint32_t points, uint32_t seed, glm::vec3 offset = glm::vec3(0));

// A closed tessellated sphere (shared vertices; the poles are one vertex).
std::vector<glm::vec3> closed_sphere(glm::vec3 centre, float radius, int rings, int segments);

// A 4 x 4 grid of closed unit cubes at `offset` (12 triangles each) whose
// faces lie exactly on BVH node planes (Ize 2013's failure case).
std::vector<glm::vec3> cube_grid(glm::vec3 offset);

struct NumericsCase {
  std::string name;         // e.g. "split-square"
  std::string description;  // one line: the geometry and the rays
  std::vector<glm::vec3> positions;
  std::vector<gpu::Ray> rays;  // closest-hit rays
  // Per ray: 1 where it passes through the interior of a closed surface (a
  // point strictly inside the split square, a ray from inside the sphere),
  // so that any watertight test hits it whatever rounding does at the
  // edges there; a miss is a leak. 0 for rays that touch only silhouette
  // edges or faces (aimed at a corner, along a face plane): the exact
  // answer there is decided by rounding, and a miss is an edge miss.
  std::vector<uint8_t> must_hit;
};

// The cases, each deterministic:
//   split-square        4002 triangles of split_square; rays straight down
//                       through 128 x 128 pixel centres, every vertex and
//                       every edge's midpoint (rounded to float)
//   split-square-1e4    the same translated by (1e4, 1e4, 0)
//   far-sphere          a closed sphere of radius 100 centred at
//                       (148376, 1234, -223423), 65536 random rays from inside
//   cube-planes         cube_grid at 0: random rays, rays along x, y and z
//                       in the planes of the faces, rays aimed at corners
//   cube-planes-1e5     the same translated by 1e5
//   face-plane          axis-parallel rays (+0 and -0 direction components)
//                       in the plane of a box face, through its edge
// (split-square and far-sphere rays must hit; the others touch edges.)
std::vector<NumericsCase> numerics_cases();

}  // namespace vkrt
