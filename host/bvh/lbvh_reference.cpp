#include "bvh/lbvh_reference.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>

#include "check.hpp"

namespace vkrt::lbvh {

using gpu::BVH_EMPTY;

std::vector<glm::vec3> canonical_positions(std::span<const glm::vec3> positions) {
  std::vector<glm::vec3> out(positions.begin(), positions.end());
  for (auto& p : out)
    for (int a = 0; a < 3; ++a)
      if (p[a] == 0.0f) p[a] = 0.0f;  // -0 -> +0
  return out;
}

Bounds triangle_box(std::span<const glm::vec3> positions, uint32_t i) {
  Bounds b;
  for (int k = 0; k < 3; ++k) b.grow(positions[3 * size_t(i) + k]);
  return b;
}

glm::vec3 triangle_centroid(std::span<const glm::vec3> positions, uint32_t i) {
  Bounds b = triangle_box(positions, i);
  return (b.lo + b.hi) * 0.5f;
}

uint32_t bits_per_axis(uint32_t morton_bits) {
  CHECK(morton_bits == 30 || morton_bits == 63);
  return morton_bits / 3;
}

// ---- Bounds ----------------------------------------------------------------
SceneBounds compute_bounds(std::span<const glm::vec3> positions, uint32_t morton_bits) {
  SceneBounds out;
  uint32_t n = uint32_t(positions.size() / 3);
  for (uint32_t i = 0; i < n; ++i) {
    out.box.grow(triangle_box(positions, i));
    out.centroids.grow(triangle_centroid(positions, i));
  }
  float cells = std::ldexp(1.0f, int(bits_per_axis(morton_bits)));
  for (int a = 0; a < 3; ++a) {
    float extent = out.centroids.hi[a] - out.centroids.lo[a];
    // A flat (or denormal-thin) axis quantises to 0 instead of dividing by ~0.
    out.scale[a] = n > 0 && extent > 0x1p-100f ? cells / extent : 0.0f;
  }
  return out;
}

// ---- Morton codes ----------------------------------------------------------
uint32_t quantize(float c, float lo, float scale, uint32_t bits) {
  float q = (c - lo) * scale;
  float top = float((1u << bits) - 1u);
  q = std::min(std::max(q, 0.0f), top);  // clamp before converting (HARD_CASES.md)
  return uint32_t(q);
}

uint64_t interleave(uint32_t x, uint32_t y, uint32_t z, uint32_t bits) {
  uint64_t code = 0;
  for (uint32_t b = 0; b < bits; ++b) {
    code |= uint64_t((x >> b) & 1u) << (3 * b + 2);
    code |= uint64_t((y >> b) & 1u) << (3 * b + 1);
    code |= uint64_t((z >> b) & 1u) << (3 * b + 0);
  }
  return code;
}

std::vector<uint64_t> morton_codes(std::span<const glm::vec3> positions, const SceneBounds& bounds,
                                   uint32_t morton_bits) {
  uint32_t n = uint32_t(positions.size() / 3), bits = bits_per_axis(morton_bits);
  std::vector<uint64_t> codes(n);
  for (uint32_t i = 0; i < n; ++i) {
    glm::vec3 c = triangle_centroid(positions, i);
    uint32_t q[3];
    for (int a = 0; a < 3; ++a) q[a] = quantize(c[a], bounds.centroids.lo[a], bounds.scale[a], bits);
    codes[i] = interleave(q[0], q[1], q[2], bits);
  }
  return codes;
}

void sort_pairs(std::vector<uint64_t>& codes, std::vector<uint32_t>& prims) {
  std::vector<uint32_t> order(codes.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return codes[a] < codes[b]; });
  std::vector<uint64_t> c(codes.size());
  std::vector<uint32_t> p(codes.size());
  for (size_t i = 0; i < order.size(); ++i) {
    c[i] = codes[order[i]];
    p[i] = prims[order[i]];
  }
  codes.swap(c);
  prims.swap(p);
}

// ---- Karras hierarchy ------------------------------------------------------
int delta(std::span<const uint64_t> codes, int64_t i, int64_t j, uint32_t key_bits) {
  int64_t n = int64_t(codes.size());
  if (j < 0 || j >= n) return -1;
  uint64_t x = codes[size_t(i)] ^ codes[size_t(j)];
  if (x == 0) return int(key_bits) + std::countl_zero(uint32_t(i ^ j));
  return std::countl_zero(x) - (64 - int(key_bits));
}

namespace {

// Node `index` splits between sorted positions `split` and split + 1: its
// children are split and split + 1 (leaves or internal nodes), their
// parent links (index << 1) | slot. Boxes are left for fit_boxes.
void set_split_node(Topology& t, int64_t index, int64_t split, bool left_leaf, bool right_leaf) {
  const size_t n = t.parents.size() / 2 + 1;
  BvhNode& node = t.nodes[size_t(index)];
  node.child[0] = {glm::vec3(0.0f), uint32_t(split), glm::vec3(0.0f), left_leaf ? 1u : 0u};
  node.child[1] = {glm::vec3(0.0f), uint32_t(split + 1), glm::vec3(0.0f), right_leaf ? 1u : 0u};
  t.parents[left_leaf ? n - 1 + size_t(split) : size_t(split)] = uint32_t(index) << 1;
  t.parents[right_leaf ? n + size_t(split) : size_t(split + 1)] = (uint32_t(index) << 1) | 1u;
}

}  // namespace

Topology karras_topology(std::span<const uint64_t> codes, uint32_t key_bits) {
  Topology t;
  int64_t n = int64_t(codes.size());
  if (n == 0) return t;
  ChildBox empty{glm::vec3(0.0f), BVH_EMPTY, glm::vec3(0.0f), 0u};
  if (n == 1) {
    t.nodes.push_back({{ChildBox{glm::vec3(0.0f), 0u, glm::vec3(0.0f), 1u}, empty}});
    t.parents = {0u};  // leaf 0's link: node 0, slot 0 (leaves start at index n - 1 = 0)
    return t;
  }
  t.nodes.resize(size_t(n - 1));
  t.parents.assign(size_t(2 * n - 1), BVH_EMPTY);
  auto d = [&](int64_t i, int64_t j) { return delta(codes, i, j, key_bits); };
  for (int64_t i = 0; i < n - 1; ++i) {
    // Direction of the range and its other end (Karras 2012, fig. 4).
    int dir = d(i, i + 1) - d(i, i - 1) >= 0 ? 1 : -1;
    int delta_min = d(i, i - dir);
    int64_t lmax = 2;
    while (d(i, i + lmax * dir) > delta_min) lmax *= 2;
    int64_t l = 0;
    for (int64_t step = lmax / 2; step >= 1; step /= 2)
      if (d(i, i + (l + step) * dir) > delta_min) l += step;
    int64_t j = i + l * dir;
    // Split position: binary search for the highest differing prefix bit.
    int delta_node = d(i, j);
    int64_t s = 0, step = l;
    do {
      step = (step + 1) / 2;
      if (d(i, i + (s + step) * dir) > delta_node) s += step;
    } while (step > 1);
    int64_t gamma = i + s * dir + std::min(dir, 0);
    int64_t first = std::min(i, j), last = std::max(i, j);
    set_split_node(t, i, gamma, first == gamma, last == gamma + 1);
  }
  return t;
}

// ---- Agglomerative hierarchy (Apetrei 2014) ---------------------------------
Topology agglomerative_topology(std::span<const uint64_t> codes, uint32_t key_bits) {
  int64_t n = int64_t(codes.size());
  if (n <= 1) return karras_topology(codes, key_bits);
  Topology t;
  t.nodes.resize(size_t(n - 1));
  t.parents.assign(size_t(2 * n - 1), BVH_EMPTY);
  auto adjacent = [&](int64_t i) { return i < 0 ? -1 : delta(codes, i, i + 1, key_bits); };
  // far_end[p]: the range end left by the first child to reach split p.
  std::vector<int64_t> far_end(size_t(n - 1), -1);
  for (int64_t k = 0; k < n; ++k) {  // the walks in leaf order; any order gives the same tree
    int64_t l = k, r = k;
    while (!(l == 0 && r == n - 1)) {
      bool left_child = l == 0 || (r != n - 1 && adjacent(r) > adjacent(l - 1));
      int64_t split = left_child ? r : l - 1;
      int64_t& other = far_end[size_t(split)];
      if (other < 0) {  // first arrival
        other = left_child ? l : r;
        break;
      }
      int64_t pl = left_child ? l : other, pr = left_child ? other : r;
      // Its index: Karras's numbering, r for a left child, l for a right
      // child or the root (decided from its own neighbours).
      bool root = pl == 0 && pr == n - 1;
      bool parent_left = !root && (pl == 0 || (pr != n - 1 && adjacent(pr) > adjacent(pl - 1)));
      int64_t index = root ? 0 : parent_left ? pr : pl;
      set_split_node(t, index, split, pl == split, pr == split + 1);
      l = pl;
      r = pr;
    }
  }
  return t;
}

// ---- Bottom-up boxes -------------------------------------------------------
void fit_boxes(Topology& t, std::span<const glm::vec3> positions, std::span<const uint32_t> sorted_prims) {
  // Children before parents: post-order over an explicit stack.
  if (t.nodes.empty()) return;
  std::vector<std::pair<uint32_t, bool>> stack{{0u, false}};
  while (!stack.empty()) {
    auto [node, expanded] = stack.back();
    stack.pop_back();
    BvhNode& n = t.nodes[node];
    if (!expanded) {
      stack.push_back({node, true});
      for (const ChildBox& c : n.child)
        if (c.count == 0 && c.ref != BVH_EMPTY) stack.push_back({c.ref, false});
      continue;
    }
    for (ChildBox& c : n.child) {
      if (c.count == 0 && c.ref == BVH_EMPTY) continue;
      Bounds b;
      if (c.count > 0) {
        for (uint32_t k = c.ref; k < c.ref + c.count; ++k) b.grow(triangle_box(positions, sorted_prims[k]));
      } else {
        const BvhNode& child = t.nodes[c.ref];
        for (const ChildBox& g : child.child)
          if (g.count != 0 || g.ref != BVH_EMPTY) b.grow(Bounds{g.lo, g.hi});
      }
      c.lo = b.lo;
      c.hi = b.hi;
    }
  }
}

Bvh build_reference(std::span<const glm::vec3> input_positions, uint32_t morton_bits) {
  std::vector<glm::vec3> positions = canonical_positions(input_positions);
  SceneBounds bounds = compute_bounds(positions, morton_bits);
  std::vector<uint64_t> codes = morton_codes(positions, bounds, morton_bits);
  std::vector<uint32_t> prims(codes.size());
  std::iota(prims.begin(), prims.end(), 0u);
  sort_pairs(codes, prims);
  Topology t = karras_topology(codes, morton_bits == 30 ? 32 : 64);
  fit_boxes(t, positions, prims);
  Bvh bvh;
  bvh.nodes = std::move(t.nodes);
  bvh.prim_ids = std::move(prims);
  return bvh;
}

}  // namespace vkrt::lbvh
