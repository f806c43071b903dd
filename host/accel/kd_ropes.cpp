// Ropes for the k-d tree (Popov, Günther, Seidel, Slusallek, "Stackless
// KD-Tree Traversal for High Performance GPU Ray Tracing", EG 2007): every
// leaf links each of its six faces to the smallest node on the other side
// whose cell holds the whole face.
#include <bit>

#include "accel/kdtree.hpp"
#include "check.hpp"

namespace vkrt {
namespace {

struct RopeBuilder {
  const KdTree& tree;
  std::vector<gpu::KdRopeNode>& out;

  // Pushes a rope down the neighbour's subtree while the neighbour's split
  // does not cut the face: a split on the face's axis leads to the child
  // next to the face; a split beside the face's extent, to the child that
  // holds the face.
  uint32_t optimise(uint32_t rope, int face, const Bounds& cell) const {
    const int face_axis = face / 2;
    const bool upper_face = face % 2 == 1;
    while (rope != gpu::KD_ROPE_NONE) {
      const gpu::KdNode& n = tree.nodes[rope];
      if (kd_is_leaf(n)) break;
      const int a = int(kd_axis(n));
      const float s = kd_split(n);
      if (a == face_axis) rope = upper_face ? rope + 1 : kd_upper(n);
      else if (s <= cell.lo[a]) rope = kd_upper(n);
      else if (s >= cell.hi[a]) rope = rope + 1;
      else break;
    }
    return rope;
  }

  void visit(uint32_t node, const Bounds& cell, const uint32_t* ropes) {
    const gpu::KdNode& n = tree.nodes[node];
    gpu::KdRopeNode& r = out[node];
    r.node = glm::uvec4(n.word, n.value, 0u, 0u);
    if (kd_is_leaf(n)) {
      uint32_t opt[6];
      for (int f = 0; f < 6; ++f) opt[f] = optimise(ropes[f], f, cell);
      r.lo = glm::vec4(cell.lo, 0.0f);
      r.hi = glm::vec4(cell.hi, 0.0f);
      r.ropes = glm::uvec4(opt[0], opt[1], opt[2], opt[3]);
      r.node.z = opt[4];
      r.node.w = opt[5];
      return;
    }
    const int a = int(kd_axis(n));
    const float s = kd_split(n);
    Bounds lower = cell, upper = cell;
    lower.hi[a] = s;
    upper.lo[a] = s;
    uint32_t lr[6], ur[6];
    for (int f = 0; f < 6; ++f) lr[f] = ur[f] = ropes[f];
    lr[2 * a + 1] = kd_upper(n);  // the lower child's upper face: the upper child
    ur[2 * a] = node + 1;         // the upper child's lower face: the lower child
    visit(node + 1, lower, lr);
    visit(kd_upper(n), upper, ur);
  }
};

}  // namespace

std::vector<gpu::KdRopeNode> build_kd_ropes(const KdTree& tree) {
  std::vector<gpu::KdRopeNode> out(tree.nodes.size());
  if (tree.nodes.empty()) return out;
  const uint32_t none[6] = {gpu::KD_ROPE_NONE, gpu::KD_ROPE_NONE, gpu::KD_ROPE_NONE,
                            gpu::KD_ROPE_NONE, gpu::KD_ROPE_NONE, gpu::KD_ROPE_NONE};
  RopeBuilder{tree, out}.visit(0, tree.box, none);
  return out;
}

std::vector<std::string> validate_kd_ropes(const KdTree& tree, std::span<const gpu::KdRopeNode> ropes) {
  std::vector<std::string> problems;
  auto fail = [&](const std::string& s) {
    if (problems.size() < 20) problems.push_back(s);
  };
  if (ropes.size() != tree.nodes.size()) return {"rope nodes and tree nodes differ in number"};
  if (tree.nodes.empty()) return problems;
  // Every node's cell, from the tree.
  std::vector<Bounds> cells(tree.nodes.size());
  std::vector<uint32_t> stack = {0};
  cells[0] = tree.box;
  while (!stack.empty()) {
    const uint32_t i = stack.back();
    stack.pop_back();
    const gpu::KdNode& n = tree.nodes[i];
    if (ropes[i].node.x != n.word || ropes[i].node.y != n.value) fail("node " + std::to_string(i) + " differs from the tree");
    if (kd_is_leaf(n)) continue;
    const int a = int(kd_axis(n));
    cells[i + 1] = cells[kd_upper(n)] = cells[i];
    cells[i + 1].hi[a] = cells[kd_upper(n)].lo[a] = kd_split(n);
    stack.push_back(i + 1);
    stack.push_back(kd_upper(n));
  }
  for (size_t i = 0; i < tree.nodes.size(); ++i) {
    if (!kd_is_leaf(tree.nodes[i])) continue;
    const gpu::KdRopeNode& r = ropes[i];
    const Bounds& c = cells[i];
    if (glm::vec3(r.lo) != c.lo || glm::vec3(r.hi) != c.hi) fail("leaf " + std::to_string(i) + ": box differs from its cell");
    const uint32_t rope[6] = {r.ropes.x, r.ropes.y, r.ropes.z, r.ropes.w, r.node.z, r.node.w};
    for (int f = 0; f < 6; ++f) {
      const int a = f / 2;
      const bool upper = f % 2 == 1;
      const float plane = upper ? c.hi[a] : c.lo[a];
      const bool on_scene_box = plane == (upper ? tree.box.hi[a] : tree.box.lo[a]);
      if (rope[f] == gpu::KD_ROPE_NONE) {
        if (!on_scene_box) fail("leaf " + std::to_string(i) + " face " + std::to_string(f) + ": no rope inside the scene");
        continue;
      }
      if (rope[f] >= cells.size()) {
        fail("leaf " + std::to_string(i) + ": rope out of range");
        continue;
      }
      const Bounds& t = cells[rope[f]];
      // The neighbour starts at the face's plane and holds the whole face.
      bool ok = (upper ? t.lo[a] : t.hi[a]) == plane;
      for (int b = 0; b < 3; ++b)
        if (b != a) ok = ok && t.lo[b] <= c.lo[b] && t.hi[b] >= c.hi[b];
      if (!ok) fail("leaf " + std::to_string(i) + " face " + std::to_string(f) + ": the rope's cell does not hold the face");
    }
  }
  return problems;
}

}  // namespace vkrt
