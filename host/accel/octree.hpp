// The octree (docs/structures.md): the scene's box halved on all three axes
// at its centre while a cell holds more than `leaf_size` triangles and the
// depth allows. Overlap policy: a triangle goes to every child that its
// part inside the cell (split clipping, clip.hpp) enters: to the lower
// half of an axis when its clipped box starts below the centre (or lies in
// the centre plane), to the upper half when it ends above (on an axis where
// the cell is flat, the lower half only). A cell whose children would
// together hold twice its references or more stays a leaf: the split
// duplicates more than it separates (octree.cpp; this also stops copies of
// one triangle, which every child they reach holds in full). Traced front to back
// (traverse_octree.glsl).
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "accel/accel.hpp"
#include "scene/scene.hpp"
#include "structures.h"

namespace vkrt {

struct Octree {
  Bounds box;                       // the root cell: the scene's box
  std::vector<gpu::OctNode> nodes;  // node 0 the root; children in runs of 8
  std::vector<uint32_t> refs;
  uint32_t max_depth = 0;           // root = 1
  uint32_t leaves = 0, empty_leaves = 0;
};

// The centre of a cell on one axis, rounded as the kernel rounds it.
inline float octree_centre(float lo, float hi) {
  const float sum = lo + hi;
  return sum * 0.5f;
}
// Child `octant`'s cell (bit 0: upper x, bit 1: upper y, bit 2: upper z).
Bounds octree_child(const Bounds& cell, uint32_t octant);

Octree build_octree(std::span<const glm::vec3> positions, const StructureOptions& options = {});

// Nodes in range and reached once, depth within the limit, every triangle
// referenced by every leaf whose interior it enters and by at least one.
std::vector<std::string> validate_octree(const Octree& tree, std::span<const glm::vec3> positions);

}  // namespace vkrt
