// BVH metrics (SAH cost, size, depth) and the structural validator. Both walk
// the tree with an explicit stack and never visit a node twice, so a corrupt
// BVH (a cycle, a reference out of range) cannot hang or crash them.
#include "bvh/metrics.hpp"

#include <cmath>
#include <sstream>

namespace vkrt {
namespace {

bool is_empty_child(const ChildBox& c) { return c.count == 0 && c.ref == gpu::BVH_EMPTY; }
bool is_leaf(const ChildBox& c) { return c.count > 0; }

double area(const glm::vec3& lo, const glm::vec3& hi) {
  const glm::dvec3 e = glm::dvec3(hi) - glm::dvec3(lo);
  return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
}

// Written with <= so that a NaN coordinate fails.
bool inside(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& plo, const glm::vec3& phi) {
  return glm::all(glm::lessThanEqual(plo, lo)) && glm::all(glm::lessThanEqual(hi, phi));
}

struct Visit {
  uint32_t node, depth;
};

}  // namespace

// --- Metrics ------------------------------------------------------------------
// SAH cost = C_t * sum_internal A(n)/A(root) + C_i * sum_leaves A(l)/A(root) |l|
// with A(root) the area of the union of node 0's children. A 1-triangle root
// (a leaf beside an empty child) costs C_i. If A(root) is 0 (all primitives on
// one point or line) every area ratio is taken as 1.
BvhMetrics compute_metrics(const Bvh& bvh) {
  BvhMetrics m;
  m.nodes = static_cast<uint32_t>(bvh.nodes.size());
  m.bytes = uint64_t(bvh.nodes.size()) * sizeof(BvhNode) + uint64_t(bvh.prim_ids.size()) * 4;
  if (bvh.nodes.empty()) return m;
  const BvhNode& root = bvh.nodes[0];
  glm::vec3 rlo = root.child[0].lo, rhi = root.child[0].hi;
  if (!is_empty_child(root.child[1])) {
    rlo = glm::min(rlo, root.child[1].lo);
    rhi = glm::max(rhi, root.child[1].hi);
  }
  const double root_area = area(rlo, rhi);
  auto ratio = [&](const ChildBox& c) { return root_area > 0 ? area(c.lo, c.hi) / root_area : 1.0; };
  m.sah_cost = is_empty_child(root.child[1]) ? 0.0 : SAH_TRAVERSAL_COST;
  m.max_depth = 1;
  std::vector<uint8_t> seen(bvh.nodes.size(), 0);
  seen[0] = 1;
  std::vector<Visit> stack{{0, 1}};
  while (!stack.empty()) {
    const Visit v = stack.back();
    stack.pop_back();
    for (const ChildBox& c : bvh.nodes[v.node].child) {
      if (is_empty_child(c)) continue;
      m.max_depth = std::max(m.max_depth, v.depth + 1);
      if (is_leaf(c)) {
        m.leaves++;
        m.sah_cost += SAH_INTERSECTION_COST * ratio(c) * c.count;
        if (m.leaf_size_histogram.size() <= c.count) m.leaf_size_histogram.resize(c.count + 1, 0);
        m.leaf_size_histogram[c.count]++;
      } else if (c.ref < bvh.nodes.size() && !seen[c.ref]) {
        seen[c.ref] = 1;
        m.sah_cost += SAH_TRAVERSAL_COST * ratio(c);
        stack.push_back({c.ref, v.depth + 1});
      }
    }
  }
  return m;
}

// --- Validator ----------------------------------------------------------------
namespace {

class Validator {
 public:
  Validator(const Bvh& bvh, const BuildInput& input)
      : bvh_(bvh), in_(input), refs_(input.boxes.size(), 0), seen_(bvh.nodes.size(), 0) {}

  std::vector<std::string> run() {
    const size_t n = in_.boxes.size();
    if (bvh_.nodes.empty()) {
      if (n != 0 || !bvh_.prim_ids.empty()) report("no nodes but ", n, " primitives");
      return finish();
    }
    if (bvh_.prim_ids.size() != n)
      report("prim_ids has ", bvh_.prim_ids.size(), " entries for ", n, " primitives");
    walk();
    for (size_t id = 0; id < n; ++id)
      if (refs_[id] != 1) report("primitive ", id, " referenced ", refs_[id], " times");
    size_t unreached = 0;
    for (uint8_t s : seen_) unreached += !s;
    if (unreached) report(unreached, " nodes are not reachable from node 0");
    return finish();
  }

 private:
  // A node to check, with the child box it was reached through.
  struct Item {
    Visit v;
    glm::vec3 lo, hi;
  };

  void walk() {
    seen_[0] = 1;
    std::vector<Item> stack{{{0, 1}, glm::vec3(0), glm::vec3(0)}};
    while (!stack.empty()) {
      const Item item = stack.back();
      const Visit v = item.v;
      stack.pop_back();
      const BvhNode& node = bvh_.nodes[v.node];
      for (int s = 0; s < 2; ++s) {
        const ChildBox& c = node.child[s];
        if (is_empty_child(c)) {
          const bool allowed = v.node == 0 && s == 1 && bvh_.nodes.size() == 1 && in_.boxes.size() == 1;
          if (!allowed) report("node ", v.node, " child ", s, " is empty");
          continue;
        }
        check_child(item, s, c);
        if (is_leaf(c)) {
          check_leaf(v.node, c);
        } else if (c.ref >= bvh_.nodes.size()) {
          report("node ", v.node, " child ", s, " refers to node ", c.ref, " of ", bvh_.nodes.size());
        } else if (seen_[c.ref]) {
          report("node ", c.ref, " reached twice (from node ", v.node, ")");
        } else {
          seen_[c.ref] = 1;
          stack.push_back({{c.ref, v.depth + 1}, c.lo, c.hi});
        }
      }
    }
  }

  // Box well formed and inside the parent's child box; depth in bounds.
  void check_child(const Item& item, int s, const ChildBox& c) {
    const Visit& v = item.v;
    if (!inside(c.lo, c.hi, c.lo, c.hi) || !std::isfinite(area(c.lo, c.hi)))
      report("node ", v.node, " child ", s, " has an empty or non-finite box");
    if (v.depth + 1 > gpu::BVH_MAX_DEPTH)
      report("node ", v.node, " child ", s, " at depth ", v.depth + 1, " > ", gpu::BVH_MAX_DEPTH);
    if (v.node == 0) return;
    if (!inside(c.lo, c.hi, item.lo, item.hi))
      report("node ", v.node, " child ", s, " box is not inside its parent's box");
  }

  void check_leaf(uint32_t node, const ChildBox& c) {
    if (uint64_t(c.ref) + c.count > bvh_.prim_ids.size()) {
      report("leaf in node ", node, " range [", c.ref, ", +", c.count, ") exceeds prim_ids");
      return;
    }
    for (uint32_t k = c.ref; k < c.ref + c.count; ++k) {
      const uint32_t id = bvh_.prim_ids[k];
      if (id >= in_.boxes.size()) {
        report("prim_ids[", k, "] = ", id, " out of range");
        continue;
      }
      refs_[id]++;
      if (!inside(in_.boxes[id].lo, in_.boxes[id].hi, c.lo, c.hi))
        report("primitive ", id, " box is not inside its leaf box (node ", node, ")");
    }
  }

  // Keeps the first kMaxProblems messages; counts the rest.
  template <class... T>
  void report(const T&... parts) {
    if (++total_ > kMaxProblems) return;
    std::ostringstream s;
    (s << ... << parts);
    problems_.push_back(s.str());
  }

  std::vector<std::string> finish() {
    if (total_ > problems_.size())
      problems_.push_back("... and " + std::to_string(total_ - problems_.size()) + " more problems");
    return std::move(problems_);
  }

  static constexpr size_t kMaxProblems = 64;
  const Bvh& bvh_;
  const BuildInput& in_;
  std::vector<uint32_t> refs_;
  std::vector<uint8_t> seen_;
  std::vector<std::string> problems_;
  size_t total_ = 0;
};

}  // namespace

std::vector<std::string> validate_bvh(const Bvh& bvh, const BuildInput& input) {
  return Validator(bvh, input).run();
}

}  // namespace vkrt
