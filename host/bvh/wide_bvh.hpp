// The wide layouts' encoder: any builder's binary BVH (bvh.hpp) collapsed
// into 4- or 8-wide nodes with quantised child boxes (shaders/shared/
// wide_node.h), and a decoded view of them for the validator and the tests.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "bvh/bvh.hpp"
#include "wide_node.h"

namespace vkrt {

struct WideBvh {
  uint32_t width = 8;               // 4 or 8
  uint32_t node_count = 0;          // 0 for an empty scene
  std::vector<uint32_t> words;      // node_count * wide_node_words(width): WideNode4 or WideNode8
  std::vector<uint32_t> prim_ids;   // the leaves' triangle order -> scene primitive id
  uint32_t max_depth = 0;           // root node = 1
  uint64_t bytes() const { return 4 * uint64_t(words.size() + prim_ids.size()); }  // nodes + prim_ids
};

uint32_t wide_node_words(uint32_t width);  // 13 (52 bytes) or 20 (80 bytes)

// Collapses `binary` (whose leaves index `positions`, 3 per triangle) into a
// tree of `width`-wide nodes, top down: each node takes its binary subtree's
// top and opens the child of largest surface area until it has `width`
// children (leaves are never opened). Leaves of more than 8 triangles are
// cut into pieces of up to 8; a node whose leaves would overflow the 5-bit
// offsets (or a node left with more than `width` children) moves some
// children into a new internal child. Children take the slots of their
// octants; boxes are quantised outward (wide_node.h). Throws when the tree
// would need 2^24 nodes or more.
WideBvh encode_wide_bvh(const Bvh& binary, std::span<const glm::vec3> positions, uint32_t width);

// One child slot as the traversal decodes it.
struct WideChild {
  enum class Kind { Empty, Internal, Leaf } kind = Kind::Empty;
  Bounds box;              // decoded (quantised) box
  uint32_t node = 0;       // Internal: node index
  uint32_t first = 0;      // Leaf: triangles [first, first + count) of prim_ids
  uint32_t count = 0;
};

// `flush_to_zero`: the decoded bounds as a device that flushes denormal
// results to zero computes them.
WideChild wide_child(const WideBvh& bvh, uint32_t node, uint32_t slot, bool flush_to_zero = false);

// Returns a list of problems (empty when valid): every primitive referenced
// exactly once, every node reached exactly once, every decoded child box
// (with and without flushing denormals) containing the exact boxes of all
// triangles below it, leaf sizes 1 to 8, depth <= BVH_MAX_DEPTH.
std::vector<std::string> validate_wide_bvh(const WideBvh& bvh, std::span<const glm::vec3> positions);

// Surface-area cost of the wide tree (same constants as BvhMetrics::sah_cost,
// over the decoded boxes: C_t per node visited, C_i per triangle).
double wide_sah_cost(const WideBvh& bvh);

}  // namespace vkrt
