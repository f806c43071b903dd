// BVH quality and size metrics, and the structural validator.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "bvh/bvh.hpp"

namespace vkrt {

// SAH cost constants (docs/bvh.md): cost = C_t * sum_internal A(n)/A(root)
//                                        + C_i * sum_leaves A(l)/A(root) * |l|
inline constexpr float SAH_TRAVERSAL_COST = 1.0f;
inline constexpr float SAH_INTERSECTION_COST = 1.0f;

struct BvhMetrics {
  double sah_cost = 0.0;
  uint32_t nodes = 0;          // BvhNode count (each holds two child boxes)
  uint32_t leaves = 0;
  uint32_t max_depth = 0;      // root node = depth 1
  uint64_t bytes = 0;          // nodes + prim_ids
  std::vector<uint32_t> leaf_size_histogram;  // [k] = number of leaves with k triangles
};

BvhMetrics compute_metrics(const Bvh& bvh);

// Returns a list of problems (empty when valid): every primitive referenced
// exactly once, every child box inside its parent's box, every primitive's box
// inside its leaf's box, no cycles, depth <= BVH_MAX_DEPTH.
std::vector<std::string> validate_bvh(const Bvh& bvh, const BuildInput& input);

}  // namespace vkrt
