// CPU BVH builds: dispatch to a builder, then lay its temporary binary tree
// out as BvhNodes (shaders/shared/bvh_node.h).
//
// Layout: node 0 holds the root's two children; the other internal nodes
// follow in depth-first preorder, left child first. A child box is its
// subtree's box, the exact (float min/max) union of its primitives' boxes.
// Leaves reference contiguous ranges of prim_ids. A 1-triangle root is
// node 0 = {leaf, empty child}; no triangles give no nodes.
#include <cmath>
#include <limits>
#include <string>

#include "bvh/bvh.hpp"
#include "check.hpp"

namespace vkrt {
namespace detail {
namespace {

ChildBox child_box(const BuildNode& n) {
  ChildBox c;
  c.lo = n.box.lo;
  c.hi = n.box.hi;
  c.ref = n.count > 0 ? n.first : 0;  // internal: set when the child is laid out
  c.count = n.count;
  return c;
}

ChildBox empty_child() {
  ChildBox c;
  c.lo = glm::vec3(std::numeric_limits<float>::infinity());
  c.hi = glm::vec3(-std::numeric_limits<float>::infinity());
  c.ref = gpu::BVH_EMPTY;
  c.count = 0;
  return c;
}

void check_finite_boxes(const BuildInput& input) {
  CHECK_MSG(input.boxes.size() == input.centroids.size(), "boxes and centroids differ in size");
  for (size_t i = 0; i < input.boxes.size(); ++i) {
    const Bounds& b = input.boxes[i];
    const glm::vec3 c = input.centroids[i];
    const bool finite = glm::all(glm::lessThanEqual(b.lo, b.hi)) &&
                        std::isfinite(b.lo.x + b.lo.y + b.lo.z + b.hi.x + b.hi.y + b.hi.z) &&
                        std::isfinite(c.x + c.y + c.z);
    CHECK_MSG(finite, "primitive " + std::to_string(i) + " has an empty or non-finite box");
  }
}

}  // namespace

Bvh flatten_build_tree(const BuildTree& tree) {
  Bvh out;
  out.prim_ids = tree.prim_ids;
  if (tree.nodes.empty()) return out;
  const BuildNode& root = tree.nodes[0];
  if (root.count > 0) {
    CHECK_MSG(root.count == 1, "only a 1-triangle root may be a leaf");
    out.nodes.push_back({{child_box(root), empty_child()}});
    return out;
  }
  // Preorder with an explicit stack: a node gets its index when popped, and
  // the left child is pushed last so its whole subtree comes first.
  struct Item {
    uint32_t build, parent, slot;
  };
  std::vector<Item> stack{{0, gpu::BVH_EMPTY, 0}};
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    const uint32_t index = static_cast<uint32_t>(out.nodes.size());
    if (it.parent != gpu::BVH_EMPTY) out.nodes[it.parent].child[it.slot].ref = index;
    const BuildNode& n = tree.nodes[it.build];
    out.nodes.push_back({{child_box(tree.nodes[n.left]), child_box(tree.nodes[n.right])}});
    if (tree.nodes[n.right].count == 0) stack.push_back({n.right, index, 1});
    if (tree.nodes[n.left].count == 0) stack.push_back({n.left, index, 0});
  }
  return out;
}

}  // namespace detail

Bvh build_cpu_bvh(const BuildInput& input, CpuBuilder builder, const CpuBuildOptions& options) {
  detail::check_finite_boxes(input);
  switch (builder) {
    case CpuBuilder::SahSweep:
      return detail::flatten_build_tree(detail::build_sah_sweep(input, options));
    case CpuBuilder::SahBinned:
      return detail::flatten_build_tree(detail::build_sah_binned(input, options));
    case CpuBuilder::MedianObject:
      return detail::flatten_build_tree(detail::build_object_median(input, options));
    case CpuBuilder::MedianSpatial:
      return detail::flatten_build_tree(detail::build_spatial_median(input, options));
  }
  CHECK_MSG(false, "unknown CpuBuilder");
  return {};
}

}  // namespace vkrt
