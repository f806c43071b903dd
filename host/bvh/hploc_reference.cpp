#include "bvh/hploc_reference.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <tuple>

#include "bvh/leaf_collapse.hpp"
#include "bvh/lbvh_reference.hpp"
#include "check.hpp"
#include "hploc.h"

namespace vkrt::hploc {
namespace {

struct Cluster {
  uint32_t id;  // a sorted leaf k < n, or n + node index
  Bounds box;
};

class Builder {
 public:
  explicit Builder(uint32_t n) : n_(n), nodes_(n - 1) {}

  // PLOC iterations until at most `target` clusters remain (1: the root).
  void merge(std::vector<Cluster>& clusters, size_t target) {
    while (clusters.size() > target) {
      const uint32_t m = uint32_t(clusters.size());
      std::vector<Bounds> boxes(m);
      for (uint32_t j = 0; j < m; ++j) boxes[j] = clusters[j].box;
      std::vector<uint32_t> nn(m);
      for (uint32_t j = 0; j < m; ++j) nn[j] = nearest_neighbour(boxes, j, gpu::HPLOC_SEARCH_RADIUS);
      std::vector<Cluster> next;
      for (uint32_t j = 0; j < m; ++j) {
        const uint32_t p = nn[j];
        const bool mutual = nn[p] == j;
        if (mutual && j > p) continue;  // merged into p's new node
        if (!mutual) {
          next.push_back(clusters[j]);
          continue;
        }
        const uint32_t index = target == 1 && m == 2 ? 0 : next_node_++;  // the root is node 0
        nodes_[index].child[0] = child_box(clusters[j]);
        nodes_[index].child[1] = child_box(clusters[p]);
        Bounds box = clusters[j].box;
        box.grow(clusters[p].box);
        next.push_back({n_ + index, box});
      }
      CHECK_MSG(next.size() < m, "H-PLOC: an iteration merged no pair");
      clusters = std::move(next);
    }
  }

  std::vector<BvhNode> take_nodes() {
    CHECK_MSG(next_node_ == n_ - 1, "H-PLOC: not n - 1 nodes");
    return std::move(nodes_);
  }

 private:
  ChildBox child_box(const Cluster& c) const {
    const bool leaf = c.id < n_;
    return ChildBox{c.box.lo, leaf ? c.id : c.id - n_, c.box.hi, leaf ? 1u : 0u};
  }

  uint32_t n_;
  std::vector<BvhNode> nodes_;
  uint32_t next_node_ = 1;  // node 0 is kept for the root
};

}  // namespace

float merge_cost(const Bounds& a, const Bounds& b) {
  return collapse_area(glm::min(a.lo, b.lo), glm::max(a.hi, b.hi));
}

uint32_t nearest_neighbour(std::span<const Bounds> boxes, uint32_t j, uint32_t radius) {
  const uint32_t m = uint32_t(boxes.size());
  const uint32_t first = j > radius ? j - radius : 0, last = std::min(m - 1, j + radius);
  uint32_t best = j;
  std::tuple<float, uint32_t, uint32_t, uint32_t> best_key;
  for (uint32_t q = first; q <= last; ++q) {
    if (q == j) continue;
    const uint32_t lower = std::min(j, q);
    const auto key = std::make_tuple(merge_cost(boxes[j], boxes[q]), q > j ? q - j : j - q, lower & 1u, lower);
    if (best == j || key < best_key) {
      best = q;
      best_key = key;
    }
  }
  return best;
}

Bvh build_reference(std::span<const glm::vec3> input_positions, uint32_t morton_bits) {
  std::vector<glm::vec3> positions = lbvh::canonical_positions(input_positions);
  const lbvh::SceneBounds bounds = lbvh::compute_bounds(positions, morton_bits);
  std::vector<uint64_t> codes = lbvh::morton_codes(positions, bounds, morton_bits);
  Bvh bvh;
  bvh.prim_ids.resize(codes.size());
  std::iota(bvh.prim_ids.begin(), bvh.prim_ids.end(), 0u);
  lbvh::sort_pairs(codes, bvh.prim_ids);
  const uint32_t n = uint32_t(codes.size());
  if (n <= 1) {  // no clusters to merge: the LBVH's root (one leaf, or none)
    bvh.nodes = lbvh::build_reference(input_positions, morton_bits).nodes;
    return bvh;
  }
  const lbvh::Topology radix = lbvh::karras_topology(codes, morton_bits == 30 ? 32 : 64);

  // Post-order over the radix tree: each subtree's cluster list and size.
  Builder builder(n);
  std::vector<std::vector<Cluster>> lists(n - 1);
  std::vector<uint32_t> sizes(n - 1, 0);
  std::vector<std::pair<uint32_t, bool>> stack{{0u, false}};
  while (!stack.empty()) {
    auto [node, expanded] = stack.back();
    stack.pop_back();
    const BvhNode& r = radix.nodes[node];
    if (!expanded) {
      stack.push_back({node, true});
      for (const ChildBox& c : r.child)
        if (c.count == 0) stack.push_back({c.ref, false});
      continue;
    }
    std::vector<Cluster>& list = lists[node];
    for (const ChildBox& c : r.child) {
      if (c.count != 0) {  // a leaf: one cluster
        list.push_back({c.ref, lbvh::triangle_box(positions, bvh.prim_ids[c.ref])});
        sizes[node] += 1;
      } else {
        list.insert(list.end(), lists[c.ref].begin(), lists[c.ref].end());
        sizes[node] += sizes[c.ref];
        std::vector<Cluster>().swap(lists[c.ref]);
      }
    }
    if (node == 0) builder.merge(list, 1);
    else if (sizes[node] > gpu::HPLOC_MERGE_THRESHOLD) builder.merge(list, gpu::HPLOC_MERGE_THRESHOLD);
  }
  bvh.nodes = builder.take_nodes();
  return bvh;
}

std::vector<BvhNode> canonical_node_order(std::span<const BvhNode> nodes) {
  std::vector<BvhNode> out;
  if (nodes.empty()) return out;
  out.reserve(nodes.size());
  struct Item {
    uint32_t node, parent, slot;
  };
  std::vector<Item> stack{{0, gpu::BVH_EMPTY, 0}};
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    const uint32_t index = uint32_t(out.size());
    if (it.parent != gpu::BVH_EMPTY) out[it.parent].child[it.slot].ref = index;
    out.push_back(nodes[it.node]);
    for (int c = 1; c >= 0; --c) {
      const ChildBox& child = nodes[it.node].child[c];
      if (child.count == 0 && child.ref != gpu::BVH_EMPTY) stack.push_back({child.ref, index, uint32_t(c)});
    }
  }
  return out;
}

}  // namespace vkrt::hploc
