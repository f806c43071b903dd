#include "bvh/wide_bvh.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cfloat>
#include <cmath>
#include <deque>

#include "bvh/metrics.hpp"
#include "check.hpp"

namespace vkrt {
namespace {

// Word offsets inside a node, the same for both widths (wide_node.h; the
// offsets are asserted in gpu/layout_asserts.cpp): six fixed words, then
// seven packed byte arrays of width/4 words each.
constexpr uint32_t WORD_ORIGIN = 0, WORD_EXPONENTS_IMASK = 3, WORD_CHILD_BASE_LEAFMASK = 4, WORD_TRI_BASE = 5,
                   WORD_ARRAYS = 6;
enum ByteArray : uint32_t { META = 0, QLO_X = 1, QHI_X = 4 };  // QLO_X + axis, QHI_X + axis

uint32_t byte_word(uint32_t width, uint32_t array, uint32_t slot) { return WORD_ARRAYS + array * (width / 4) + slot / 4; }

uint32_t get_byte(const uint32_t* node, uint32_t width, uint32_t array, uint32_t slot) {
  return (node[byte_word(width, array, slot)] >> (8 * (slot % 4))) & 0xFFu;
}

void set_byte(uint32_t* node, uint32_t width, uint32_t array, uint32_t slot, uint32_t value) {
  node[byte_word(width, array, slot)] |= (value & 0xFFu) << (8 * (slot % 4));
}

float flush(float x) { return std::fabs(x) < FLT_MIN ? std::copysign(0.0f, x) : x; }

// A decoded lower bound must not exceed the exact one, with or without a
// device's flush of a denormal result; an upper bound must not fall below.
bool lower_bound_holds(float origin, uint32_t q, float scale, float exact) {
  const float d = gpu::wide_decode(origin, q, scale);
  return d <= exact && flush(d) <= exact;
}

bool upper_bound_holds(float origin, uint32_t q, float scale, float exact) {
  const float d = gpu::wide_decode(origin, q, scale);
  return d >= exact && flush(d) >= exact;
}

// The grid origin is the node's lower corner; a denormal one moves down to
// -FLT_MIN or 0 so that a flushing device reads the same origin.
float grid_origin(float lo) {
  if (lo != 0.0f && std::fabs(lo) < FLT_MIN) return lo < 0.0f ? -FLT_MIN : 0.0f;
  return lo;
}

// The smallest biased exponent whose 255 steps from `origin` reach `hi`.
// Worked example: a node from 0 to 10 on x needs a step of at least
// 10/255 = 0.039, so 2^-4 = 0.0625 (biased 123): q = 160 decodes to 10.
uint32_t grid_exponent(float origin, float hi) {
  const double extent = double(hi) - double(origin);
  int e = -126;
  if (extent > 0) e = std::clamp(int(std::ceil(std::log2(extent / 255.0))), -126, 127);
  while (e < 127 && !upper_bound_holds(origin, 255, gpu::wide_scale(uint32_t(e + 127)), hi)) ++e;
  return uint32_t(e + 127);
}

uint32_t quantise_lower(float origin, float scale, float exact) {
  double q = std::floor((double(exact) - double(origin)) / double(scale));
  uint32_t qi = uint32_t(std::clamp(q, 0.0, 255.0));
  while (qi > 0 && !lower_bound_holds(origin, qi, scale, exact)) --qi;
  CHECK_MSG(lower_bound_holds(origin, qi, scale, exact), "wide BVH: a lower bound below the node's origin");
  return qi;
}

uint32_t quantise_upper(float origin, float scale, float exact) {
  double q = std::ceil((double(exact) - double(origin)) / double(scale));
  uint32_t qi = uint32_t(std::clamp(q, 0.0, 255.0));
  while (qi < 255 && !upper_bound_holds(origin, qi, scale, exact)) ++qi;
  CHECK_MSG(upper_bound_holds(origin, qi, scale, exact), "wide BVH: an upper bound beyond the node's grid");
  return qi;
}

// Half the surface area in double, for the grouping and the cost: a float
// one overflows for extents above about 1.8e19.
double area(const Bounds& b) {
  const glm::dvec3 e = glm::dvec3(b.hi) - glm::dvec3(b.lo);
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

Bounds triangle_box(std::span<const glm::vec3> positions, uint32_t prim) {
  Bounds b;
  for (int k = 0; k < 3; ++k) b.grow(positions[3 * size_t(prim) + k]);
  return b;
}

// A child of a wide node before it is encoded: a binary node (its two
// children are its children), a leaf (a range of the binary prim_ids) or a
// group the encoder made (its children listed).
struct Item {
  enum class Kind { Binary, Leaf, Group } kind = Kind::Leaf;
  Bounds box;
  uint32_t node = 0;
  uint32_t first = 0, count = 0;
  std::vector<Item> group;
};

class Encoder {
 public:
  Encoder(const Bvh& binary, std::span<const glm::vec3> positions, uint32_t width)
      : binary_(binary), positions_(positions), width_(width), words_per_node_(wide_node_words(width)) {}

  WideBvh encode() {
    WideBvh out;
    out.width = width_;
    if (binary_.nodes.empty()) return out;
    Item root;
    root.kind = Item::Kind::Binary;
    root.node = 0;
    for (const ChildBox& c : binary_.nodes[0].child)
      if (c.count != 0 || c.ref != gpu::BVH_EMPTY) root.box.grow(Bounds{c.lo, c.hi});
    std::deque<Pending> queue;
    queue.push_back({0, std::move(root), 1});
    out.node_count = 1;
    while (!queue.empty()) {
      Pending p = std::move(queue.front());
      queue.pop_front();
      out.max_depth = std::max(out.max_depth, p.depth);
      encode_node(out, p, queue);
    }
    out.words.resize(size_t(out.node_count) * words_per_node_, 0u);
    CHECK(out.prim_ids.size() == binary_.prim_ids.size());
    return out;
  }

 private:
  struct Pending {
    uint32_t index;
    Item item;
    uint32_t depth;
  };

  void open(Item& item, std::vector<Item>& out) const {
    if (item.kind == Item::Kind::Group) {
      for (Item& c : item.group) out.push_back(std::move(c));
      return;
    }
    CHECK(item.kind == Item::Kind::Binary);
    for (const ChildBox& c : binary_.nodes[item.node].child) {
      if (c.count == 0 && c.ref == gpu::BVH_EMPTY) continue;
      if (c.count == 0) {
        Item child;
        child.kind = Item::Kind::Binary;
        child.box = Bounds{c.lo, c.hi};
        child.node = c.ref;
        out.push_back(std::move(child));
        continue;
      }
      for (uint32_t first = c.ref; first < c.ref + c.count; first += gpu::WIDE_MAX_LEAF_TRIANGLES) {
        Item leaf;
        leaf.first = first;
        leaf.count = std::min(gpu::WIDE_MAX_LEAF_TRIANGLES, c.ref + c.count - first);
        if (leaf.count == c.count) leaf.box = Bounds{c.lo, c.hi};
        else
          for (uint32_t i = first; i < first + leaf.count; ++i)
            leaf.box.grow(triangle_box(positions_, binary_.prim_ids[i]));
        out.push_back(std::move(leaf));
      }
    }
  }

  // The node's children: open the largest openable child while there is room.
  std::vector<Item> collapse(Item& item) const {
    std::vector<Item> items;
    open(item, items);
    while (items.size() < width_) {
      // Float areas, as the GPU encoder computes them, so that both open the
      // same children (an overflowed area ties at infinity: the first wins).
      int best = -1;
      float best_area = -1.0f;
      for (size_t i = 0; i < items.size(); ++i)
        if (items[i].kind != Item::Kind::Leaf && detail::half_area(items[i].box) > best_area) {
          best = int(i);
          best_area = detail::half_area(items[i].box);
        }
      if (best < 0) break;
      Item opened = std::move(items[size_t(best)]);
      items.erase(items.begin() + best);
      open(opened, items);
    }
    fit(items);
    return items;
  }

  // Leaves are laid out smallest first, so the largest leaf's offset is the
  // total minus the largest count.
  static bool offsets_fit(const std::vector<Item>& items) {
    uint32_t total = 0, largest = 0;
    for (const Item& it : items)
      if (it.kind == Item::Kind::Leaf) {
        total += it.count;
        largest = std::max(largest, it.count);
      }
    return total - largest <= gpu::WIDE_MAX_LEAF_OFFSET;
  }

  // Too many children, or leaf offsets beyond 5 bits: merge the pair with the
  // smallest union (at least one of them a leaf when the offsets overflow)
  // into a group, which becomes an internal child.
  void fit(std::vector<Item>& items) const {
    while (items.size() > width_ || !offsets_fit(items)) {
      const bool need_leaf = items.size() <= width_;
      size_t a = 0, b = 0;
      double best = -1.0;
      for (size_t i = 0; i < items.size(); ++i)
        for (size_t j = i + 1; j < items.size(); ++j) {
          if (need_leaf && items[i].kind != Item::Kind::Leaf && items[j].kind != Item::Kind::Leaf) continue;
          Bounds u = items[i].box;
          u.grow(items[j].box);
          if (best < 0.0 || area(u) < best) {
            best = area(u);
            a = i;
            b = j;
          }
        }
      CHECK(a != b);
      Item group;
      group.kind = Item::Kind::Group;
      group.box = items[a].box;
      group.box.grow(items[b].box);
      group.group.push_back(std::move(items[a]));
      group.group.push_back(std::move(items[b]));
      items.erase(items.begin() + long(b));
      items.erase(items.begin() + long(a));
      items.push_back(std::move(group));
    }
  }

  // slot -> item (-1 empty): greedily, the (child, slot) pair whose centre
  // offset points most along the slot's octant first.
  std::array<int, 8> assign_slots(const std::vector<Item>& items, const Bounds& box) const {
    struct Candidate {
      float score;
      int item, slot;
    };
    std::vector<Candidate> candidates;
    const glm::vec3 centre = box.centre();
    for (size_t i = 0; i < items.size(); ++i) {
      const glm::vec3 d = items[i].box.centre() - centre;
      for (uint32_t s = 0; s < width_; ++s) {
        const float sx = (s & 1) ? 1.0f : -1.0f, sy = (s & 2) ? 1.0f : -1.0f;
        const float sz = width_ == 8 ? ((s & 4) ? 1.0f : -1.0f) : 0.0f;
        candidates.push_back({d.x * sx + d.y * sy + d.z * sz, int(i), int(s)});
      }
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    std::array<int, 8> slot_item;
    slot_item.fill(-1);
    std::vector<bool> placed(items.size(), false);
    for (const Candidate& c : candidates) {
      if (placed[size_t(c.item)] || slot_item[size_t(c.slot)] >= 0) continue;
      placed[size_t(c.item)] = true;
      slot_item[size_t(c.slot)] = c.item;
    }
    return slot_item;
  }

  void encode_node(WideBvh& out, Pending& p, std::deque<Pending>& queue) {
    std::vector<Item> items = collapse(p.item);
    CHECK(!items.empty() && items.size() <= width_);
    Bounds box;
    for (const Item& it : items) box.grow(it.box);
    const std::array<int, 8> slot_item = assign_slots(items, box);

    out.words.resize(size_t(out.node_count) * words_per_node_, 0u);
    uint32_t* node = &out.words[size_t(p.index) * words_per_node_];
    const glm::vec3 origin{grid_origin(box.lo.x), grid_origin(box.lo.y), grid_origin(box.lo.z)};
    uint32_t exponents[3];
    for (int k = 0; k < 3; ++k) {
      node[WORD_ORIGIN + k] = std::bit_cast<uint32_t>(origin[k]);
      exponents[k] = grid_exponent(origin[k], box.hi[k]);
    }
    uint32_t imask = 0, leafmask = 0;
    const uint32_t child_base = out.node_count;
    const uint32_t tri_base = uint32_t(out.prim_ids.size());
    std::vector<uint32_t> leaf_slots;
    for (uint32_t s = 0; s < width_; ++s) {
      if (slot_item[s] < 0) continue;
      Item& it = items[size_t(slot_item[s])];
      for (int k = 0; k < 3; ++k) {
        const float scale = gpu::wide_scale(exponents[k]);
        set_byte(node, width_, QLO_X + k, s, quantise_lower(origin[k], scale, it.box.lo[k]));
        set_byte(node, width_, QHI_X + k, s, quantise_upper(origin[k], scale, it.box.hi[k]));
      }
      if (it.kind == Item::Kind::Leaf) {
        leafmask |= 1u << s;
        leaf_slots.push_back(s);
      } else {
        imask |= 1u << s;
        if (out.node_count >= (1u << gpu::WIDE_CHILD_BASE_BITS))
          throw Error("wide BVH: more than 2^24 nodes (" + std::to_string(width_) +
                      "-wide layout's child index); use --layout bvh2 for this scene");
        queue.push_back({out.node_count++, std::move(it), p.depth + 1});
      }
    }
    std::stable_sort(leaf_slots.begin(), leaf_slots.end(), [&](uint32_t a, uint32_t b) {
      return items[size_t(slot_item[a])].count < items[size_t(slot_item[b])].count;
    });
    for (uint32_t s : leaf_slots) {
      const Item& it = items[size_t(slot_item[s])];
      const uint32_t offset = uint32_t(out.prim_ids.size()) - tri_base;
      CHECK(offset <= gpu::WIDE_MAX_LEAF_OFFSET && it.count >= 1 && it.count <= gpu::WIDE_MAX_LEAF_TRIANGLES);
      set_byte(node, width_, META, s, (it.count - 1) << 5 | offset);
      for (uint32_t i = it.first; i < it.first + it.count; ++i) out.prim_ids.push_back(binary_.prim_ids[i]);
    }
    node[WORD_EXPONENTS_IMASK] = exponents[0] | exponents[1] << 8 | exponents[2] << 16 | imask << 24;
    node[WORD_CHILD_BASE_LEAFMASK] = (imask ? child_base : 0u) | leafmask << gpu::WIDE_CHILD_BASE_BITS;
    node[WORD_TRI_BASE] = tri_base;
  }

  const Bvh& binary_;
  std::span<const glm::vec3> positions_;
  uint32_t width_;
  uint32_t words_per_node_;
};

}  // namespace

uint32_t wide_node_words(uint32_t width) {
  CHECK_MSG(width == 4 || width == 8, "wide BVH: width must be 4 or 8");
  return WORD_ARRAYS + 7 * (width / 4);
}

WideBvh encode_wide_bvh(const Bvh& binary, std::span<const glm::vec3> positions, uint32_t width) {
  CHECK_MSG(width == 4 || width == 8, "wide BVH: width must be 4 or 8");
  return Encoder(binary, positions, width).encode();
}

WideChild wide_child(const WideBvh& bvh, uint32_t node_index, uint32_t slot, bool flush_to_zero) {
  CHECK(node_index < bvh.node_count && slot < bvh.width);
  const uint32_t* node = &bvh.words[size_t(node_index) * wide_node_words(bvh.width)];
  const uint32_t imask = node[WORD_EXPONENTS_IMASK] >> 24;
  const uint32_t leafmask = node[WORD_CHILD_BASE_LEAFMASK] >> gpu::WIDE_CHILD_BASE_BITS;
  WideChild c;
  const uint32_t bit = 1u << slot;
  if (!((imask | leafmask) & bit)) return c;
  for (int k = 0; k < 3; ++k) {
    const float origin = std::bit_cast<float>(node[WORD_ORIGIN + k]);
    const float scale = gpu::wide_scale((node[WORD_EXPONENTS_IMASK] >> (8 * k)) & 0xFFu);
    float lo = gpu::wide_decode(origin, get_byte(node, bvh.width, QLO_X + k, slot), scale);
    float hi = gpu::wide_decode(origin, get_byte(node, bvh.width, QHI_X + k, slot), scale);
    c.box.lo[k] = flush_to_zero ? flush(lo) : lo;
    c.box.hi[k] = flush_to_zero ? flush(hi) : hi;
  }
  if (imask & bit) {
    c.kind = WideChild::Kind::Internal;
    c.node = (node[WORD_CHILD_BASE_LEAFMASK] & gpu::WIDE_CHILD_BASE_MASK) + uint32_t(std::popcount(imask & (bit - 1)));
  } else {
    const uint32_t meta = get_byte(node, bvh.width, META, slot);
    c.kind = WideChild::Kind::Leaf;
    c.first = node[WORD_TRI_BASE] + (meta & 31u);
    c.count = (meta >> 5) + 1;
  }
  return c;
}

namespace {

bool contains(const Bounds& outer, const Bounds& inner) {
  return glm::all(glm::lessThanEqual(outer.lo, inner.lo)) && glm::all(glm::greaterThanEqual(outer.hi, inner.hi));
}

}  // namespace

std::vector<std::string> validate_wide_bvh(const WideBvh& bvh, std::span<const glm::vec3> positions) {
  std::vector<std::string> problems;
  auto problem = [&](const std::string& p) {
    if (problems.size() < 20) problems.push_back(p);
  };
  const size_t triangles = positions.size() / 3;
  if (bvh.node_count == 0) {
    if (triangles != 0) problem("empty wide BVH over " + std::to_string(triangles) + " triangles");
    return problems;
  }
  if (bvh.words.size() != size_t(bvh.node_count) * wide_node_words(bvh.width)) problem("node words do not match the count");
  if (bvh.prim_ids.size() != triangles) problem("prim_ids hold " + std::to_string(bvh.prim_ids.size()) + " of " +
                                                std::to_string(triangles) + " triangles");
  if (!problems.empty()) return problems;
  std::vector<uint32_t> parents(bvh.node_count, 0), depth(bvh.node_count, 0), slot_uses(bvh.prim_ids.size(), 0);
  std::vector<uint32_t> prim_uses(triangles, 0);
  depth[0] = 1;
  // Children come after their parents (breadth-first order): depth forward,
  // exact boxes backward.
  for (uint32_t n = 0; n < bvh.node_count; ++n) {
    uint32_t children = 0;
    for (uint32_t s = 0; s < bvh.width; ++s) {
      WideChild c = wide_child(bvh, n, s);
      if (c.kind == WideChild::Kind::Empty) continue;
      ++children;
      if (c.kind == WideChild::Kind::Internal) {
        if (c.node <= n || c.node >= bvh.node_count) {
          problem("node " + std::to_string(n) + " slot " + std::to_string(s) + ": child node " + std::to_string(c.node) +
                  " out of order or range");
          return problems;
        }
        ++parents[c.node];
        depth[c.node] = depth[n] + 1;
      } else {
        if (c.count < 1 || c.count > gpu::WIDE_MAX_LEAF_TRIANGLES || size_t(c.first) + c.count > bvh.prim_ids.size()) {
          problem("node " + std::to_string(n) + " slot " + std::to_string(s) + ": leaf range out of bounds");
          return problems;
        }
        for (uint32_t i = c.first; i < c.first + c.count; ++i) {
          ++slot_uses[i];
          if (bvh.prim_ids[i] >= triangles) problem("prim id " + std::to_string(bvh.prim_ids[i]) + " out of range");
          else ++prim_uses[bvh.prim_ids[i]];
        }
      }
    }
    if (children == 0) problem("node " + std::to_string(n) + " has no children");
    if (depth[n] > gpu::BVH_MAX_DEPTH) problem("node " + std::to_string(n) + " deeper than BVH_MAX_DEPTH");
  }
  for (uint32_t n = 1; n < bvh.node_count; ++n)
    if (parents[n] != 1) problem("node " + std::to_string(n) + " has " + std::to_string(parents[n]) + " parents");
  for (size_t i = 0; i < slot_uses.size(); ++i)
    if (slot_uses[i] != 1) problem("triangle slot " + std::to_string(i) + " in " + std::to_string(slot_uses[i]) + " leaves");
  for (size_t i = 0; i < prim_uses.size(); ++i)
    if (prim_uses[i] != 1) problem("primitive " + std::to_string(i) + " referenced " + std::to_string(prim_uses[i]) + " times");
  if (!problems.empty()) return problems;

  std::vector<Bounds> exact(bvh.node_count);
  for (uint32_t n = bvh.node_count; n-- > 0;) {
    for (uint32_t s = 0; s < bvh.width; ++s) {
      for (bool ftz : {false, true}) {
        WideChild c = wide_child(bvh, n, s, ftz);
        if (c.kind == WideChild::Kind::Empty) continue;
        Bounds inner;
        if (c.kind == WideChild::Kind::Internal) inner = exact[c.node];
        else
          for (uint32_t i = c.first; i < c.first + c.count; ++i) inner.grow(triangle_box(positions, bvh.prim_ids[i]));
        if (!ftz) exact[n].grow(inner);
        if (!contains(c.box, inner))
          problem("node " + std::to_string(n) + " slot " + std::to_string(s) + (ftz ? " (flushed)" : "") +
                  ": decoded box does not contain its triangles");
      }
    }
  }
  return problems;
}

double wide_sah_cost(const WideBvh& bvh) {
  if (bvh.node_count == 0) return 0.0;
  Bounds root;
  for (uint32_t s = 0; s < bvh.width; ++s) {
    WideChild c = wide_child(bvh, 0, s);
    if (c.kind != WideChild::Kind::Empty) root.grow(c.box);
  }
  const double root_area = area(root);
  if (!(root_area > 0)) return 0.0;
  double cost = SAH_TRAVERSAL_COST;  // the root is always visited
  for (uint32_t n = 0; n < bvh.node_count; ++n)
    for (uint32_t s = 0; s < bvh.width; ++s) {
      WideChild c = wide_child(bvh, n, s);
      if (c.kind == WideChild::Kind::Internal) cost += SAH_TRAVERSAL_COST * area(c.box) / root_area;
      if (c.kind == WideChild::Kind::Leaf) cost += SAH_INTERSECTION_COST * c.count * area(c.box) / root_area;
    }
  return cost;
}

}  // namespace vkrt
