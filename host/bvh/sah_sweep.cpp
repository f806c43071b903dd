// Full-sweep SAH builder (MacDonald & Booth, "Heuristics for ray tracing
// using space subdivision", 1990; the sweep as in Wald, Boulos & Shirley,
// "Ray Tracing Deformable Scenes Using Dynamic Bounding Volume Hierarchies",
// ACM TOG 26(1), 2007).
//
// Every node evaluates, on each axis, every split of its primitives sorted by
// centroid: cost = C_t + (A_L N_L + A_R N_R) C_i / A_parent. The primitives
// are sorted once per axis by (centroid, primitive id), so ties are
// deterministic; a split partitions the other two axes' lists stably, which
// keeps every node's three lists sorted without sorting again. Each node then
// costs O(N): the suffix areas (one backward pass) and the sweep (one forward
// pass) per axis, plus the partition. The build is O(N log N) for balanced
// trees and O(N * depth) in general; depth is bounded (below).
//
// Leaf rule: a node with one primitive is a leaf; a node with at most
// max_leaf_size primitives becomes a leaf where no split costs less than the
// leaf, N C_i; a larger node is always split (at the best SAH split). The root
// is always split when it has 2 or more primitives, because the node layout
// allows an empty child only in a 1-triangle root.
//
// Depth guard: from depth MEDIAN_GUARD_DEPTH on (bvh.hpp), and for a node whose
// centroids all coincide (no sweep can separate them: e.g. N copies of one
// triangle), the node is split at the object median of its longest centroid
// axis instead. That halves N, so the tree never exceeds BVH_MAX_DEPTH.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "bvh/bvh.hpp"
#include "bvh/top_down_build.hpp"

namespace vkrt::detail {
namespace {

struct Split {
  int axis = -1;       // -1: make a leaf
  uint32_t left = 0;   // primitives on the left, in the axis' sorted order
  double cost = std::numeric_limits<double>::infinity();  // sum A_i N_i
};

// Lower cost wins; at equal cost the split nearer the middle (balance).
bool better(double cost, uint32_t left, uint32_t n, const Split& best) {
  if (cost != best.cost) return cost < best.cost;
  auto off = [n](uint32_t k) { return std::abs(2 * int64_t(k) - int64_t(n)); };
  return off(left) < off(best.left);
}

class SweepBuilder {
 public:
  SweepBuilder(const BuildInput& input, const CpuBuildOptions& options)
      : in_(input), opt_(options), max_leaf_(std::max(options.max_leaf_size, 1u)) {}

  BuildTree build() {
    const uint32_t n = static_cast<uint32_t>(in_.boxes.size());
    if (n == 0) return {};
    sort_axes();
    right_area_.resize(n + 1);
    is_left_.resize(n);
    scratch_.resize(n);
    tree_.nodes.emplace_back();
    build_top_down(tree_.nodes, 0, Task{0, n, 1}, 
                   [this](const Task& t, BuildNode& node, uint32_t) { return try_split(t, node); });
    tree_.prim_ids = std::move(order_[0]);
    return std::move(tree_);
  }

 private:
  struct Task {
    uint32_t first, count, depth;
  };

  // The best split of t (the chosen axis' order kept, the others
  // partitioned), or a leaf.
  ChildTasks<Task> try_split(const Task& t, BuildNode& node) {
    const Split s = choose(t, node.box);
    if (s.axis < 0) return std::nullopt;
    partition(s.axis, t.first, t.count, s.left);
    return std::make_pair(Task{t.first, s.left, t.depth + 1}, Task{t.first + s.left, t.count - s.left, t.depth + 1});
  }

  // --- Sort once per axis by (centroid, id) ---------------------------------
  void sort_axes() {
    const uint32_t n = static_cast<uint32_t>(in_.centroids.size());
    std::vector<std::pair<float, uint32_t>> keys(n);
    for (int a = 0; a < 3; ++a) {
      for (uint32_t i = 0; i < n; ++i) keys[i] = {in_.centroids[i][a], i};
      std::sort(keys.begin(), keys.end());
      order_[a].resize(n);
      for (uint32_t i = 0; i < n; ++i) order_[a][i] = keys[i].second;
    }
  }

  float centroid_extent(int axis, uint32_t first, uint32_t n) const {
    const auto& o = order_[axis];
    return in_.centroids[o[first + n - 1]][axis] - in_.centroids[o[first]][axis];
  }

  Bounds union_box(uint32_t first, uint32_t n) const {
    Bounds b;
    for (uint32_t i = first; i < first + n; ++i) b.grow(in_.boxes[order_[0][i]]);
    return b;
  }

  // --- Choose a split, or a leaf (axis -1); also returns the node's box ------
  Split choose(const Task& t, Bounds& box) {
    const uint32_t n = t.count;
    const bool may_leaf = n == 1 || (t.depth > 1 && n <= max_leaf_);
    int longest = 0;
    for (int a = 1; a < 3; ++a)
      if (centroid_extent(a, t.first, n) > centroid_extent(longest, t.first, n)) longest = a;
    if (n == 1 || t.depth >= MEDIAN_GUARD_DEPTH || centroid_extent(longest, t.first, n) <= 0) {
      box = union_box(t.first, n);  // depth guard / coincident centroids
      if (may_leaf) return {};
      return {longest, n / 2, 0.0};
    }
    Split best;
    for (int a = 0; a < 3; ++a) sweep(a, t.first, n, best, a == 0 ? &box : nullptr);
    // Costs scaled by A_parent, so a flat or point-like node needs no division.
    const double area = half_area(box);
    const double split_cost = opt_.traversal_cost * area + opt_.intersection_cost * best.cost;
    const double leaf_cost = opt_.intersection_cost * double(n) * area;
    if (may_leaf && split_cost >= leaf_cost) return {};
    return best;
  }

  // Suffix areas in one backward pass, then every split in one forward pass.
  void sweep(int axis, uint32_t first, uint32_t n, Split& best, Bounds* box) {
    const uint32_t* ids = order_[axis].data() + first;
    Bounds right;
    for (uint32_t i = n - 1; i > 0; --i) {
      right.grow(in_.boxes[ids[i]]);
      right_area_[i] = half_area(right);
    }
    if (box) {
      right.grow(in_.boxes[ids[0]]);
      *box = right;
    }
    Bounds left;
    for (uint32_t i = 1; i < n; ++i) {
      left.grow(in_.boxes[ids[i - 1]]);
      const double cost = double(half_area(left)) * i + double(right_area_[i]) * (n - i);
      if (better(cost, i, n, best)) best = {axis, i, cost};
    }
  }

  // --- Split: the chosen axis is already in order; partition the others -----
  void partition(int axis, uint32_t first, uint32_t n, uint32_t left) {
    const uint32_t* ids = order_[axis].data() + first;
    for (uint32_t i = 0; i < n; ++i) is_left_[ids[i]] = i < left;
    for (int a = 0; a < 3; ++a) {
      if (a == axis) continue;
      uint32_t* o = order_[a].data() + first;
      uint32_t l = 0, r = 0;
      for (uint32_t i = 0; i < n; ++i) {
        if (is_left_[o[i]]) o[l++] = o[i];
        else scratch_[r++] = o[i];
      }
      std::copy(scratch_.begin(), scratch_.begin() + r, o + l);
    }
  }

  const BuildInput& in_;
  CpuBuildOptions opt_;
  uint32_t max_leaf_;
  std::array<std::vector<uint32_t>, 3> order_;
  std::vector<float> right_area_;
  std::vector<uint8_t> is_left_;
  std::vector<uint32_t> scratch_;
  BuildTree tree_;
};

}  // namespace

BuildTree build_sah_sweep(const BuildInput& input, const CpuBuildOptions& options) {
  return SweepBuilder(input, options).build();
}

}  // namespace vkrt::detail
