// CPU reference of the GPU leaf collapse (shaders/lbvh_collapse.comp),
// applied to H-PLOC's trees of one triangle per leaf: bottom-up, a subtree
// of at most max_leaf triangles becomes one leaf where the SAH says it pays
// (C_i · N · A(node) <= its subtree's cost, C_t = C_i = 1 as in metrics.hpp;
// never the root); the triangles are then laid out in the tree's
// depth-first order, so every leaf is a contiguous range, and the remaining
// internal nodes are numbered in preorder (child 0's subtree first). The
// costs are floats computed in one fixed order without fused operations,
// on both sides, so the GPU makes the same decisions: its tree equals this
// one node for node.
#pragma once
#include <cstdint>

#include "bvh/bvh.hpp"

namespace vkrt {

// Half the surface area of a box as the collapse computes it (float,
// (xy + yz) + zx).
float collapse_area(const glm::vec3& lo, const glm::vec3& hi);

// `tree`: leaves of one triangle (count 1), any node numbering, root 0.
Bvh collapse_leaves(const Bvh& tree, uint32_t max_leaf);

}  // namespace vkrt
