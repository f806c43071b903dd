// The node layouts the traversal reads: the binary BVH (bvh_node.h, the
// reference) and the 4- and 8-wide compressed BVHs (wide_node.h) encoded
// from it (wide_bvh.hpp).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace vkrt {

enum class BvhLayout { Bvh2, Bvh4, Bvh8 };

inline constexpr BvhLayout DEFAULT_LAYOUT = BvhLayout::Bvh2;

// "bvh2", "bvh4", "bvh8"; throws listing them.
BvhLayout parse_layout(const std::string& name);
std::string layout_name(BvhLayout layout);
std::vector<BvhLayout> all_layouts();
std::string all_layout_names();  // comma-separated
uint32_t layout_width(BvhLayout layout);  // children per node: 2, 4, 8

}  // namespace vkrt
