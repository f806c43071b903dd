#include "bvh/leaf_collapse.hpp"

#include <vector>

#include "check.hpp"

namespace vkrt {
namespace {

struct Stats {
  uint32_t size = 0;  // triangles below
  uint32_t kept = 0;  // internal nodes left below and including it (0 once collapsed)
  float cost = 0;     // SAH cost of the subtree, times the root area
  bool collapse = false;
};

}  // namespace

float collapse_area(const glm::vec3& lo, const glm::vec3& hi) {
  const glm::vec3 e = hi - lo;
  const float xy = e.x * e.y, yz = e.y * e.z, zx = e.z * e.x;
  const float sum = xy + yz;
  return sum + zx;
}

Bvh collapse_leaves(const Bvh& tree, uint32_t max_leaf) {
  const size_t internal = tree.nodes.size();
  if (internal == 0 || tree.prim_ids.size() < 2) {  // nothing to collapse: a copy
    Bvh out;
    out.nodes = tree.nodes;
    out.prim_ids = tree.prim_ids;
    return out;
  }
  // Post-order over the internal nodes.
  std::vector<Stats> stats(internal);
  std::vector<std::pair<uint32_t, bool>> stack{{0u, false}};
  while (!stack.empty()) {
    auto [node, expanded] = stack.back();
    stack.pop_back();
    const BvhNode& n = tree.nodes[node];
    if (!expanded) {
      stack.push_back({node, true});
      for (const ChildBox& c : n.child)
        if (c.count == 0) stack.push_back({c.ref, false});
      continue;
    }
    Stats child[2];
    for (int s = 0; s < 2; ++s) {
      const ChildBox& c = n.child[s];
      CHECK_MSG(c.count <= 1, "collapse_leaves: leaves of one triangle only");
      child[s] = c.count ? Stats{1, 0, collapse_area(c.lo, c.hi), false} : stats[c.ref];
    }
    const float area = collapse_area(glm::min(n.child[0].lo, n.child[1].lo), glm::max(n.child[0].hi, n.child[1].hi));
    Stats& st = stats[node];
    st.size = child[0].size + child[1].size;
    const float children = child[0].cost + child[1].cost;
    const float as_node = area + children;
    const float as_leaf = area * float(st.size);
    st.collapse = node != 0 && st.size <= max_leaf && as_leaf <= as_node;
    st.cost = st.collapse ? as_leaf : as_node;
    st.kept = st.collapse ? 0 : 1 + child[0].kept + child[1].kept;
  }

  // The kept nodes in preorder, the triangles in depth-first order: a node
  // at index p whose triangles start at o has child 0 at p + 1 and o, child
  // 1 at p + 1 + kept(child 0) and o + size(child 0) (what the GPU computes
  // from the same counts).
  auto size_of = [&](const ChildBox& c) { return c.count ? 1u : stats[c.ref].size; };
  auto kept_of = [&](const ChildBox& c) { return c.count ? 0u : stats[c.ref].kept; };
  Bvh out;
  out.nodes.resize(stats[0].kept);
  out.prim_ids.assign(tree.prim_ids.size(), gpu::BVH_EMPTY);
  // A subtree's triangles from offset o on, depth first.
  auto place_leaves = [&](const ChildBox& c, uint32_t o) {
    std::vector<ChildBox> todo{c};
    while (!todo.empty()) {
      const ChildBox x = todo.back();
      todo.pop_back();
      if (x.count) {
        out.prim_ids[o++] = tree.prim_ids[x.ref];
        continue;
      }
      todo.push_back(tree.nodes[x.ref].child[1]);
      todo.push_back(tree.nodes[x.ref].child[0]);
    }
  };
  struct Item {
    uint32_t node, index, offset;
  };
  uint32_t placed_nodes = 0;
  std::vector<Item> order{{0, 0, 0}};
  while (!order.empty()) {
    const Item it = order.back();
    order.pop_back();
    ++placed_nodes;
    const BvhNode& src = tree.nodes[it.node];
    BvhNode& dst = out.nodes[it.index];
    for (uint32_t s = 0; s < 2; ++s) {
      const ChildBox& c = src.child[s];
      const uint32_t index = it.index + 1 + (s == 1 ? kept_of(src.child[0]) : 0);
      const uint32_t offset = it.offset + (s == 1 ? size_of(src.child[0]) : 0);
      dst.child[s] = c;
      if (c.count == 0 && !stats[c.ref].collapse) {  // stays a node
        dst.child[s].ref = index;
        order.push_back({c.ref, index, offset});
      } else {  // a leaf: one triangle, or a collapsed subtree
        dst.child[s].ref = offset;
        dst.child[s].count = size_of(c);
        place_leaves(c, offset);
      }
    }
  }
  const uint32_t next = placed_nodes;
  CHECK_MSG(next == stats[0].kept, "collapse_leaves: lost nodes");
  for (uint32_t id : out.prim_ids) CHECK_MSG(id != gpu::BVH_EMPTY, "collapse_leaves: a triangle not placed");
  return out;
}

}  // namespace vkrt
