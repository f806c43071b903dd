// The acceleration structures vkrt traces, one axis (docs/structures.md):
// none (every triangle per ray), a regular grid, an octree, a k-d tree
// traced with a stack or with ropes, and a builder's BVH in the binary,
// 4-wide or 8-wide node layout. One registry (accel_registry()) that the
// commands, the bench and the tests read; one trace kernel per kind and
// access (shaders/kernels.cmake, gpu/trace_pass.hpp). The host forms and
// builders are grid.hpp, octree.hpp, kdtree.hpp and bvh/; the device form
// is GpuAccel (gpu/gpu_accel.hpp).
//
// On the command line one option names it: --structure takes every name
// below, and `bvh` for the BVH in the layout --layout names (default
// bvh2); --layout stays as that alias (--structure bvh --layout bvh4 is
// --structure bvh4).
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vkrt {

enum class Accel { None, Grid, Octree, KdTree, KdRopes, Bvh2, Bvh4, Bvh8 };

inline constexpr Accel DEFAULT_ACCEL = Accel::Bvh2;

struct AccelInfo {
  Accel accel;
  const char* name;  // as --structure takes it
  const char* what;  // one line for the help texts
};
std::span<const AccelInfo> accel_registry();  // in enum order
std::string accel_name(Accel accel);
// A registry name; throws listing them.
Accel parse_accel(const std::string& name);
std::string all_accel_names(const std::string& separator = ",");  // registry order

bool is_bvh(Accel accel);            // Bvh2, Bvh4, Bvh8
uint32_t bvh_width(Accel accel);     // children per node: 2, 4, 8; 0 for the cell structures
Accel bvh_of_width(uint32_t width);  // 2, 4 or 8
std::vector<Accel> bvh_layouts();    // Bvh2, Bvh4, Bvh8
std::string bvh_layout_names(const std::string& separator = ",");
// "bvh2", "bvh4", "bvh8"; throws "unknown layout" listing them.
Accel parse_bvh_layout(const std::string& name);

// --structure NAME with --layout L (absent: bvh2): `bvh` is the BVH in L,
// any other name itself (then L, when given, must agree). Throws naming
// both options on a conflict.
Accel parse_structure(const std::string& structure, const std::optional<std::string>& layout);
// The names --structure takes: the registry's and "bvh".
std::string all_structure_names(const std::string& separator = ",");

// The parameters of the cell structures' builders (their defaults are the
// ones --help lists).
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
