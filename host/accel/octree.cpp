#include "accel/octree.hpp"

#include <algorithm>

#include "accel/clip.hpp"
#include "check.hpp"

namespace vkrt {

Bounds octree_child(const Bounds& cell, uint32_t octant) {
  Bounds c = cell;
  for (int a = 0; a < 3; ++a) {
    const float mid = octree_centre(cell.lo[a], cell.hi[a]);
    if (octant & (1u << a)) c.lo[a] = mid;
    else c.hi[a] = mid;
  }
  return c;
}

namespace {

constexpr size_t kMaxChildReferences = 2;

struct Ref {
  uint32_t prim;
  Bounds box;  // the triangle's part in the cell
};

class Builder {
 public:
  Builder(std::span<const glm::vec3> positions, const StructureOptions& o, Octree& tree)
      : positions_(positions), o_(o), tree_(tree) {}

  void build(uint32_t index, const Bounds& cell, std::vector<Ref>& refs, uint32_t depth) {
    tree_.max_depth = std::max(tree_.max_depth, depth);
    if (refs.size() > o_.leaf_size && depth < max_depth()) {
      std::vector<Ref> children[8];
      size_t held = 0;
      for (uint32_t c = 0; c < 8; ++c) {
        const Bounds child = octree_child(cell, c);
        for (const Ref& r : refs) {
          if (!goes_to(r.box, cell, c)) continue;
          if (auto b = clip_triangle_to_box(&positions_[3 * size_t(r.prim)], child)) children[c].push_back({r.prim, *b});
        }
        held += children[c].size();
      }
      // Subdivide only while the children together hold fewer than
      // kMaxChildReferences times the cell's references: at or beyond it the
      // centre planes cut more triangles than they separate (large triangles
      // crossing them, or lying in a plane that four children share), and
      // going deeper would multiply the references level after level. A
      // cluster inside one octant goes on down (it is separated deeper).
      // Worked example, 9 triangles: 8 small ones in one octant and a large
      // one in every child hold 8 + 8 = 16 < 18: the cell splits; 9 large
      // ones lying in one z plane go to the 4 lower-z children, 36 >= 18, and
      // 9 that all cross the x plane only to 2 children, 18 >= 18: leaves;
      // 100k copies of one triangle go down until the triangle crosses a
      // centre plane, then stop.
      if (held < kMaxChildReferences * refs.size()) {
        std::vector<Ref>().swap(refs);
        const uint32_t base = uint32_t(tree_.nodes.size());
        CHECK_MSG(base < gpu::OCT_INTERNAL - 8, "octree: too many nodes");
        tree_.nodes.resize(base + 8);
        tree_.nodes[index] = {gpu::OCT_INTERNAL | base, 0u};
        for (uint32_t c = 0; c < 8; ++c) build(base + c, octree_child(cell, c), children[c], depth + 1);
        return;
      }
    }
    const uint32_t first = uint32_t(tree_.refs.size());
    for (const Ref& r : refs) tree_.refs.push_back(r.prim);
    if (tree_.refs.size() >= (1ull << 31)) throw Error("octree: more than 2^31 triangle references (lower --octree-depth)");
    tree_.nodes[index] = {uint32_t(refs.size()), first};
    tree_.leaves++;
    if (refs.empty()) tree_.empty_leaves++;
  }

 private:
  uint32_t max_depth() const { return std::min(o_.octree_depth, gpu::OCTREE_MAX_DEPTH); }

  // The policy of octree.hpp per axis: lower half when lo < centre or the
  // box lies in the centre plane; upper half when hi > centre.
  static bool goes_to(const Bounds& b, const Bounds& cell, uint32_t octant) {
    for (int a = 0; a < 3; ++a) {
      const float mid = octree_centre(cell.lo[a], cell.hi[a]);
      const bool lower = b.lo[a] < mid || (b.lo[a] == mid && b.hi[a] == mid);
      const bool upper = b.hi[a] > mid;
      if (!((octant & (1u << a)) ? upper : lower)) return false;
    }
    return true;
  }

  std::span<const glm::vec3> positions_;
  const StructureOptions& o_;
  Octree& tree_;
};


}  // namespace

Octree build_octree(std::span<const glm::vec3> positions, const StructureOptions& options) {
  CHECK_MSG(positions.size() % 3 == 0, "positions must hold 3 vertices per triangle");
  const size_t n = positions.size() / 3;
  Octree tree;
  if (n == 0) return tree;
  for (const glm::vec3& p : positions) tree.box.grow(p);
  std::vector<Ref> refs(n);
  for (size_t t = 0; t < n; ++t) {
    refs[t].prim = uint32_t(t);
    for (int k = 0; k < 3; ++k) refs[t].box.grow(positions[3 * t + k]);
  }
  tree.nodes.resize(1);
  Builder(positions, options, tree).build(0, tree.box, refs, 1);
  return tree;
}

std::vector<std::string> validate_octree(const Octree& tree, std::span<const glm::vec3> positions) {
  std::vector<std::string> problems;
  auto fail = [&](const std::string& s) {
    if (problems.size() < 20) problems.push_back(s);
  };
  const size_t n = positions.size() / 3;
  if (n == 0) {
    if (!tree.nodes.empty()) fail("an empty scene with nodes");
    return problems;
  }
  if (tree.nodes.empty()) return {"no nodes"};
  struct Item {
    uint32_t node;
    Bounds cell;
    uint32_t depth;
  };
  std::vector<uint8_t> seen(tree.nodes.size(), 0);
  std::vector<uint32_t> referenced(n, 0);
  std::vector<Item> stack = {{0, tree.box, 1}};
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    if (it.node >= tree.nodes.size() || seen[it.node]++) {
      fail("node " + std::to_string(it.node) + " out of range or reached twice");
      continue;
    }
    if (it.depth > gpu::OCTREE_MAX_DEPTH) fail("depth beyond OCTREE_MAX_DEPTH");
    const gpu::OctNode& nd = tree.nodes[it.node];
    if (nd.word & gpu::OCT_INTERNAL) {
      const uint32_t base = nd.word & ~gpu::OCT_INTERNAL;
      for (uint32_t c = 0; c < 8; ++c) stack.push_back({base + c, octree_child(it.cell, c), it.depth + 1});
      continue;
    }
    if (uint64_t(nd.value) + nd.word > tree.refs.size()) {
      fail("leaf " + std::to_string(it.node) + " beyond refs");
      continue;
    }
    for (uint32_t i = 0; i < nd.word; ++i) {
      const uint32_t r = tree.refs[nd.value + i];
      if (r >= n) fail("reference to triangle " + std::to_string(r));
      else referenced[r]++;
    }
  }
  for (size_t i = 0; i < seen.size(); ++i)
    if (!seen[i]) fail("node " + std::to_string(i) + " unreachable");
  for (size_t t = 0; t < n; ++t)
    if (!referenced[t]) fail("triangle " + std::to_string(t) + " in no leaf");
  if (!problems.empty()) return problems;
  std::vector<Item> walk;
  for (size_t t = 0; t < n && problems.empty(); ++t) {
    const glm::vec3* v = &positions[3 * t];
    Bounds tb;
    for (int k = 0; k < 3; ++k) tb.grow(v[k]);
    walk.assign(1, {0, tree.box, 1});
    while (!walk.empty()) {
      Item it = walk.back();
      walk.pop_back();
      const gpu::OctNode& nd = tree.nodes[it.node];
      if (nd.word & gpu::OCT_INTERNAL) {
        const uint32_t base = nd.word & ~gpu::OCT_INTERNAL;
        for (uint32_t c = 0; c < 8; ++c) {
          const Bounds child = octree_child(it.cell, c);
          // On an axis where the cell is flat both halves are its plane: the
          // policy puts everything in the lower one.
          bool flat_upper = false;
          for (int a = 0; a < 3; ++a) flat_upper = flat_upper || ((c >> a) & 1u && it.cell.lo[a] == it.cell.hi[a]);
          if (flat_upper) continue;
          bool touch = true;
          for (int a = 0; a < 3; ++a) touch = touch && tb.lo[a] <= child.hi[a] && tb.hi[a] >= child.lo[a];
          if (touch) walk.push_back({base + c, child, it.depth + 1});
        }
        continue;
      }
      const auto begin = tree.refs.begin() + nd.value, end = begin + nd.word;
      if (triangle_enters_cell(v, it.cell) && std::find(begin, end, uint32_t(t)) == end)
        fail("triangle " + std::to_string(t) + " enters leaf " + std::to_string(it.node) + " but is not in it");
    }
  }
  return problems;
}

}  // namespace vkrt
