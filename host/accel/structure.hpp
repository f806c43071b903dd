// The acceleration structures of the lecture's table beside the BVH
// (docs/structures.md): none (every triangle per ray), a regular grid, an
// octree, a k-d tree (traced with a stack or with ropes) and the BVH of a
// builder. One list (structure_registry()) that the commands, the bench and
// the tests read; the host forms and builders are grid.hpp, octree.hpp and
// kdtree.hpp, the device forms and kernels gpu/structure_pass.hpp.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vkrt {

enum class StructureKind { None, Grid, Octree, KdTree, KdRopes, Bvh };

struct StructureInfo {
  StructureKind kind;
  const char* name;  // as --structure takes it
  const char* what;  // one line for the help texts
};
std::span<const StructureInfo> structure_registry();
std::string structure_name(StructureKind kind);
// A registry name; throws listing them.
StructureKind parse_structure(const std::string& name);
std::vector<StructureKind> parse_structure_list(const std::string& list);  // comma-separated
std::string all_structure_names(const std::string& separator = ",");  // registry order

// The parameters of the structures' builders (their defaults are the ones
// --help lists).
struct StructureOptions {
  float grid_lambda = 2.0f;     // grid cells ~ lambda * triangles
  uint32_t leaf_size = 8;       // octree: subdivide a cell holding more
  uint32_t octree_depth = 16;   // octree: deepest level (root = 1), at most OCTREE_MAX_DEPTH
  float kd_traversal_cost = 1.0f;     // k-d SAH: C_t per inner node
  float kd_intersection_cost = 1.5f;  // k-d SAH: C_i per triangle
  float kd_empty_bonus = 0.2f;        // k-d SAH: cost x (1 - bonus) when a side is empty
  bool grid_on_gpu = true;      // grid: built on the device (count, scan, scatter), else on the host
};

}  // namespace vkrt
