#include "bvh/bvh_layout.hpp"

#include "check.hpp"

namespace vkrt {

BvhLayout parse_layout(const std::string& name) {
  for (BvhLayout layout : all_layouts())
    if (name == layout_name(layout)) return layout;
  throw Error("unknown layout '" + name + "' (known: " + all_layout_names() + ")");
}

std::string layout_name(BvhLayout layout) {
  switch (layout) {
    case BvhLayout::Bvh2: return "bvh2";
    case BvhLayout::Bvh4: return "bvh4";
    case BvhLayout::Bvh8: return "bvh8";
  }
  return "?";
}

std::vector<BvhLayout> all_layouts() { return {BvhLayout::Bvh2, BvhLayout::Bvh4, BvhLayout::Bvh8}; }

std::string all_layout_names() {
  std::string out;
  for (BvhLayout layout : all_layouts()) out += (out.empty() ? "" : ",") + layout_name(layout);
  return out;
}

uint32_t layout_width(BvhLayout layout) {
  switch (layout) {
    case BvhLayout::Bvh2: return 2;
    case BvhLayout::Bvh4: return 4;
    case BvhLayout::Bvh8: return 8;
  }
  return 2;
}

}  // namespace vkrt
