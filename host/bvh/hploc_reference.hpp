// CPU reference of the GPU H-PLOC builder (shaders/lbvh_hploc.comp; Benthin,
// Meister, Barczak et al., "H-PLOC: Hierarchical Parallel Locally-Ordered
// Clustering for Bounding Volume Hierarchy Construction", HPG 2024).
//
// The LBVH's radix tree over the sorted Morton codes (karras_topology) is
// walked bottom-up; each subtree carries a list of clusters in Morton
// order, its children's lists one after the other. A subtree of more than
// HPLOC_MERGE_THRESHOLD primitives merges its list down to that many
// clusters (the root: down to one) by PLOC iterations: every cluster finds
// its nearest neighbour within HPLOC_SEARCH_RADIUS positions (the smallest
// merge cost, ties broken as in nearest_neighbour), and mutual nearest
// neighbours merge into a new node. The tree's shape depends only on the
// input, not on any schedule, so the GPU builds this very tree; only the
// numbering of its nodes (allocated by an atomic counter there) differs,
// which canonical_node_order removes.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "bvh/bvh.hpp"

namespace vkrt::hploc {

// Half the surface area of the union of two boxes, in float with no fused
// operations: the merge cost the GPU computes (its `precise` variables).
float merge_cost(const Bounds& a, const Bounds& b);

// Index of the nearest neighbour of cluster j among boxes[j - radius, j +
// radius] (clamped to the list), by the strict order (cost, distance |q - j|,
// lower index of the pair even first, lower index): the global minimum of
// that order over pairs is a mutual pair, so every iteration merges at least
// one pair, and equal boxes pair up (0, 1), (2, 3), ... into a balanced tree
// instead of a chain.
uint32_t nearest_neighbour(std::span<const Bounds> boxes, uint32_t j, uint32_t radius);

// The whole build, identical to the GPU's up to node numbering: the LBVH's
// sorted leaves (prim_ids as the LBVH's), nodes with the root at 0.
Bvh build_reference(std::span<const glm::vec3> positions, uint32_t morton_bits = 30);

// The same tree with its internal nodes renumbered in preorder (child 0's
// subtree first): two builds of one tree shape compare equal byte for byte.
std::vector<BvhNode> canonical_node_order(std::span<const BvhNode> nodes);

}  // namespace vkrt::hploc
