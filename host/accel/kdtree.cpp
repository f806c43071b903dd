#include "accel/kdtree.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "accel/clip.hpp"
#include "check.hpp"

namespace vkrt {
namespace {

// One event of a triangle's (clipped) box on one axis. At equal positions
// ends come before planars before starts (Wald & Havran 2006, section 4.2).
enum EventType : uint8_t { END = 0, PLANAR = 1, START = 2 };
struct Event {
  float pos;
  uint32_t prim;
  EventType type;
  bool operator<(const Event& o) const {
    if (pos != o.pos) return pos < o.pos;
    if (type != o.type) return type < o.type;
    return prim < o.prim;
  }
};
using Events = std::vector<Event>;

void add_events(Events* events, uint32_t prim, const Bounds& b) {
  for (int a = 0; a < 3; ++a) {
    if (b.lo[a] == b.hi[a]) {
      events[a].push_back({b.lo[a], prim, PLANAR});
    } else {
      events[a].push_back({b.lo[a], prim, START});
      events[a].push_back({b.hi[a], prim, END});
    }
  }
}

double half_area(const Bounds& b) {
  const glm::dvec3 e = glm::dvec3(b.hi) - glm::dvec3(b.lo);
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

struct Split {
  int axis = -1;
  float pos = 0;
  double cost = 0;
};

class Builder {
 public:
  Builder(std::span<const glm::vec3> positions, const StructureOptions& o, KdTree& tree)
      : positions_(positions), o_(o), tree_(tree), side_(positions.size() / 3, 0) {}

  // Builds the subtree of a cell with `n` triangles whose events are
  // `events` (consumed), in preorder from tree_.nodes.size().
  void build(Events* events, uint32_t n, const Bounds& box, uint32_t depth) {
    tree_.max_depth = std::max(tree_.max_depth, depth);
    const uint32_t index = uint32_t(tree_.nodes.size());
    tree_.nodes.push_back({});
    const Split split = depth < depth_limit_ ? find_split(events, n, box) : Split{};
    if (split.axis < 0) {
      make_leaf(index, events[0], n);
      return;
    }
    Bounds left_box = box, right_box = box;
    left_box.hi[split.axis] = split.pos;
    right_box.lo[split.axis] = split.pos;
    Events left[3], right[3];
    uint32_t nl = 0, nr = 0;
    distribute(events, split, left_box, right_box, left, right, nl, nr);
    build(left, nl, left_box, depth + 1);
    const uint32_t upper = uint32_t(tree_.nodes.size());
    CHECK_MSG(upper < (1u << 30), "k-d tree: more than 2^30 nodes");
    build(right, nr, right_box, depth + 1);
    tree_.nodes[index] = {uint32_t(split.axis) | (upper << 2), std::bit_cast<uint32_t>(split.pos)};
  }

  uint32_t depth_limit_ = 1;

 private:
  double cost(const Bounds& box, int axis, float pos, uint32_t nl, uint32_t nr, double area) const {
    Bounds l = box, r = box;
    l.hi[axis] = pos;
    r.lo[axis] = pos;
    double c = o_.kd_traversal_cost + o_.kd_intersection_cost * (half_area(l) * nl + half_area(r) * nr) / area;
    if (nl == 0 || nr == 0) c *= 1.0 - o_.kd_empty_bonus;
    return c;
  }

  // The sweep over each axis's sorted events: at each position p, N_L
  // counts the triangles with lo < p and those planar at p, N_R those with
  // hi > p (the classification of distribute()).
  Split find_split(const Events* events, uint32_t n, const Bounds& box) const {
    Split best;
    if (n == 0) return best;
    const double area = half_area(box);
    if (!(area > 0)) return best;
    best.cost = o_.kd_intersection_cost * n;  // the leaf's cost: a split must beat it
    for (int a = 0; a < 3; ++a) {
      const Events& e = events[a];
      uint32_t nl = 0, nr = n;
      for (size_t i = 0; i < e.size();) {
        const float p = e[i].pos;
        uint32_t ends = 0, planars = 0, starts = 0;
        while (i < e.size() && e[i].pos == p && e[i].type == END) ++ends, ++i;
        while (i < e.size() && e[i].pos == p && e[i].type == PLANAR) ++planars, ++i;
        while (i < e.size() && e[i].pos == p && e[i].type == START) ++starts, ++i;
        nr -= ends + planars;
        if (box.lo[a] < p && p < box.hi[a]) {
          const double c = cost(box, a, p, nl + planars, nr, area);
          if (c < best.cost) best = {a, p, c};
        }
        nl += starts + planars;
      }
    }
    return best;
  }

  void make_leaf(uint32_t index, const Events& axis0, uint32_t n) {
    CHECK_MSG(n < (1u << 30), "k-d tree: a leaf of 2^30 triangles");
    const uint32_t first = uint32_t(tree_.refs.size());
    for (const Event& e : axis0)
      if (e.type != END) tree_.refs.push_back(e.prim);
    std::sort(tree_.refs.begin() + first, tree_.refs.end());
    CHECK(tree_.refs.size() - first == n);
    if (tree_.refs.size() >= (1ull << 31)) throw Error("k-d tree: more than 2^31 triangle references");
    tree_.nodes[index] = {gpu::KD_LEAF | (n << 2), first};
    tree_.leaves++;
    if (n == 0) tree_.empty_leaves++;
  }

  // Classifies every triangle by the split (1 lower, 2 upper, 3 both), keeps
  // the one-sided triangles' events in order, clips the straddling ones to
  // each child and merges their new events in.
  void distribute(Events* events, const Split& s, const Bounds& left_box, const Bounds& right_box, Events* left,
                  Events* right, uint32_t& nl, uint32_t& nr) {
    std::vector<uint32_t> straddling;
    for (const Event& e : events[s.axis]) {
      if (e.type == END) continue;
      uint8_t side = 0;
      if (e.type == PLANAR) side = e.pos <= s.pos ? 1 : 2;  // lo == hi: lower when <= split
      else side = e.pos < s.pos ? 1 : 0;                     // START: lo < split
      side_[e.prim] = side;
    }
    for (const Event& e : events[s.axis])
      if (e.type == END && e.pos > s.pos) side_[e.prim] |= 2;  // hi > split
    for (const Event& e : events[s.axis])
      if (e.type != END && side_[e.prim] == 3) straddling.push_back(e.prim);
    for (int a = 0; a < 3; ++a) {
      for (const Event& e : events[a]) {
        if (side_[e.prim] == 1) left[a].push_back(e);
        else if (side_[e.prim] == 2) right[a].push_back(e);
      }
      Events().swap(events[a]);
    }
    for (const Event& e : left[0]) nl += e.type != END;
    for (const Event& e : right[0]) nr += e.type != END;
    Events new_left[3], new_right[3];
    for (uint32_t prim : straddling) {
      const glm::vec3* v = &positions_[3 * size_t(prim)];
      if (auto b = clip_triangle_to_box(v, left_box)) add_events(new_left, prim, *b), ++nl;
      if (auto b = clip_triangle_to_box(v, right_box)) add_events(new_right, prim, *b), ++nr;
      side_[prim] = 0;
    }
    for (const Event& e : left[0]) side_[e.prim] = 0;
    for (const Event& e : right[0]) side_[e.prim] = 0;
    for (int a = 0; a < 3; ++a) {
      merge_into(left[a], new_left[a]);
      merge_into(right[a], new_right[a]);
    }
  }

  static void merge_into(Events& list, Events& extra) {
    if (extra.empty()) return;
    std::sort(extra.begin(), extra.end());
    Events merged(list.size() + extra.size());
    std::merge(list.begin(), list.end(), extra.begin(), extra.end(), merged.begin());
    list.swap(merged);
  }

  std::span<const glm::vec3> positions_;
  const StructureOptions& o_;
  KdTree& tree_;
  std::vector<uint8_t> side_;  // per triangle, during distribute()
};

}  // namespace

float kd_split(const gpu::KdNode& n) { return std::bit_cast<float>(n.value); }

uint32_t kd_depth_limit(uint64_t n) {
  const double d = 8.0 + 1.3 * std::log2(double(std::max<uint64_t>(n, 1)));
  return std::min<uint32_t>(gpu::KD_MAX_DEPTH, uint32_t(d));
}

KdTree build_kdtree(std::span<const glm::vec3> positions, const StructureOptions& options) {
  CHECK_MSG(positions.size() % 3 == 0, "positions must hold 3 vertices per triangle");
  const size_t n = positions.size() / 3;
  CHECK_MSG(n < (1u << 30), "k-d tree: at most 2^30 triangles");
  KdTree tree;
  if (n == 0) return tree;
  for (const glm::vec3& p : positions) tree.box.grow(p);
  Events events[3];
  for (auto& e : events) e.reserve(2 * n);
  for (size_t t = 0; t < n; ++t) {
    Bounds b;
    for (int k = 0; k < 3; ++k) b.grow(positions[3 * t + k]);
    add_events(events, uint32_t(t), b);
  }
  for (auto& e : events) std::sort(e.begin(), e.end());
  Builder builder(positions, options, tree);
  builder.depth_limit_ = kd_depth_limit(n);
  builder.build(events, uint32_t(n), tree.box, 1);
  return tree;
}

namespace {


bool contains(std::span<const uint32_t> refs, uint32_t prim) { return std::find(refs.begin(), refs.end(), prim) != refs.end(); }

}  // namespace

std::vector<std::string> validate_kdtree(const KdTree& tree, std::span<const glm::vec3> positions) {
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
  // Structure: every node reached once, in range, splits inside the cell.
  struct Item {
    uint32_t node;
    Bounds box;
    uint32_t depth;
  };
  std::vector<uint8_t> seen(tree.nodes.size(), 0);
  std::vector<Item> stack = {{0, tree.box, 1}};
  std::vector<uint32_t> referenced(n, 0);
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    if (it.node >= tree.nodes.size()) {
      fail("node index " + std::to_string(it.node) + " out of range");
      continue;
    }
    if (seen[it.node]++) {
      fail("node " + std::to_string(it.node) + " reached twice");
      continue;
    }
    if (it.depth > gpu::KD_MAX_DEPTH) fail("depth beyond KD_MAX_DEPTH");
    const gpu::KdNode& nd = tree.nodes[it.node];
    if (kd_is_leaf(nd)) {
      if (uint64_t(nd.value) + kd_count(nd) > tree.refs.size()) {
        fail("leaf " + std::to_string(it.node) + " beyond refs");
        continue;
      }
      for (uint32_t i = 0; i < kd_count(nd); ++i) {
        const uint32_t r = tree.refs[nd.value + i];
        if (r >= n) fail("reference to triangle " + std::to_string(r));
        else referenced[r]++;
      }

      continue;
    }
    const uint32_t a = kd_axis(nd);
    const float s = kd_split(nd);
    if (!(it.box.lo[a] < s && s < it.box.hi[a])) fail("node " + std::to_string(it.node) + ": split outside its cell");
    Bounds l = it.box, r = it.box;
    l.hi[a] = s;
    r.lo[a] = s;
    stack.push_back({it.node + 1, l, it.depth + 1});
    stack.push_back({kd_upper(nd), r, it.depth + 1});
  }
  for (size_t i = 0; i < seen.size(); ++i)
    if (!seen[i]) fail("node " + std::to_string(i) + " unreachable");
  for (size_t t = 0; t < n; ++t)
    if (!referenced[t]) fail("triangle " + std::to_string(t) + " in no leaf");
  if (!problems.empty()) return problems;
  // Coverage: every leaf whose interior a triangle enters references it;
  // per triangle, the leaves its box touches, found by walking down.
  std::vector<Item> walk;
  for (size_t t = 0; t < n && problems.empty(); ++t) {
    const glm::vec3* v = &positions[3 * t];
    Bounds tb;
    for (int k = 0; k < 3; ++k) tb.grow(v[k]);
    walk.assign(1, {0, tree.box, 1});
    while (!walk.empty()) {
      Item it = walk.back();
      walk.pop_back();
      const gpu::KdNode& nd = tree.nodes[it.node];
      if (kd_is_leaf(nd)) {
        std::span<const uint32_t> refs(tree.refs.data() + nd.value, kd_count(nd));
        if (triangle_enters_cell(v, it.box) && !contains(refs, uint32_t(t)))
          fail("triangle " + std::to_string(t) + " enters leaf " + std::to_string(it.node) + " but is not in it");
        continue;
      }
      const uint32_t a = kd_axis(nd);
      const float sp = kd_split(nd);
      Bounds l = it.box, r = it.box;
      l.hi[a] = sp;
      r.lo[a] = sp;
      if (tb.lo[a] <= sp) walk.push_back({it.node + 1, l, it.depth + 1});
      if (tb.hi[a] >= sp) walk.push_back({kd_upper(nd), r, it.depth + 1});
    }
  }
  return problems;
}

}  // namespace vkrt
