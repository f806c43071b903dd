// Binned SAH builder (Wald, "On fast Construction of SAH-based Bounding
// Volume Hierarchies", IEEE Symposium on Interactive Ray Tracing 2007), on
// options.threads std::threads.
//
// Each node bins its primitives' centroids into B equal bins per axis over
// the node's centroid bounds (B = SAH_BINS, or N for a node of N < SAH_BINS
// primitives), and evaluates the SAH at the B - 1 bin boundaries of every
// axis: cost = C_t + (A_L N_L + A_R N_R) C_i / A. Each bin keeps the union of
// its primitives' boxes, so the children's boxes come out of the parent's
// bins. The builder partitions primitive references (box, centroid, id) in
// place rather than ids, so that each level reads memory in order.
//
// Leaf rule and depth guard as in the sweep (sah_sweep.cpp): one primitive is
// a leaf; at most max_leaf_size primitives become a leaf where no split costs
// less than N C_i; the root is always split; from MEDIAN_GUARD_DEPTH on, and
// where all centroids coincide, the node is split at the object median.
//
// Threads (deterministic: the tree never depends on thread timing):
//  1. top phase: nodes with more than N / TOP_SPLIT primitives are split one
//     by one, their binning and partition split across the threads in
//     TOP_SLICES fixed slices, whatever the thread count (bin unions and
//     counts are exact, and the slices' left parts are joined in slice
//     order, so nothing depends on the thread count or timing);
//  2. the remaining subtrees are jobs, largest first, taken by the threads
//     from an atomic counter; each builds into its own node list over its own
//     disjoint range of prim_ids; the lists are grafted in job order.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <thread>

#include "bvh/bvh.hpp"
#include "bvh/top_down_build.hpp"

namespace vkrt::detail {
namespace {

constexpr uint32_t SAH_BINS = 32;
constexpr uint32_t TOP_SPLIT = 32;            // nodes above N / TOP_SPLIT are split by the top phase
constexpr unsigned TOP_SLICES = 4;            // top-phase nodes are binned and partitioned in 4 slices

struct PrimRef {
  Bounds box;
  glm::vec3 centroid;
  uint32_t id;
};

struct Bin {
  Bounds box;
  uint32_t count = 0;
};
using Bins = std::array<std::array<Bin, SAH_BINS>, 3>;

// A node's range of references with its box and centroid bounds.
struct Range {
  uint32_t first = 0, count = 0, depth = 1;
  Bounds box, centroids;
};

// The bin of centroid c on one axis: floor((c - lo) * scale), clamped.
struct Binner {
  uint32_t bins;
  glm::vec3 lo{0.0f}, scale{0.0f};
  Binner(const Bounds& centroids, uint32_t count) : bins(std::clamp(count, 2u, SAH_BINS)) {
    lo = centroids.lo;
    const glm::vec3 e = centroids.extent();
    for (int a = 0; a < 3; ++a) scale[a] = e[a] > 0 ? float(bins) * (1.0f - 1e-6f) / e[a] : 0.0f;
  }
  uint32_t bin(const glm::vec3& c, int axis) const {
    const float f = (c[axis] - lo[axis]) * scale[axis];
    return std::min(uint32_t(std::max(f, 0.0f)), bins - 1);
  }
  glm::uvec3 bins_of(const glm::vec3& c) const {
    const glm::vec3 f = glm::max((c - lo) * scale, glm::vec3(0.0f));
    return glm::min(glm::uvec3(f), glm::uvec3(bins - 1));
  }
};

struct Split {
  int axis = -1;      // -1: leaf; -2: object median
  uint32_t bin = 0;   // left = bins [0, bin]
  double cost = std::numeric_limits<double>::infinity();  // sum A_i N_i
};

void bin_range(const PrimRef* refs, uint32_t count, const Binner& binner, Bins& out) {
  for (int a = 0; a < 3; ++a)
    for (uint32_t k = 0; k < binner.bins; ++k) out[a][k] = {};
  for (uint32_t i = 0; i < count; ++i) {
    const PrimRef& r = refs[i];
    const glm::uvec3 k = binner.bins_of(r.centroid);
    for (int a = 0; a < 3; ++a) {
      Bin& b = out[a][k[a]];
      b.box.grow(r.box);
      ++b.count;
    }
  }
}

Range bounds_of(const std::vector<PrimRef>& refs, uint32_t first, uint32_t count, uint32_t depth) {
  Range r{first, count, depth, {}, {}};
  for (uint32_t i = first; i < first + count; ++i) {
    r.box.grow(refs[i].box);
    r.centroids.grow(refs[i].centroid);
  }
  return r;
}

class BinnedBuilder {
 public:
  BinnedBuilder(const BuildInput& input, const CpuBuildOptions& options)
      : opt_(options), max_leaf_(std::max(options.max_leaf_size, 1u)), threads_(std::max(options.threads, 1u)) {
    refs_.resize(input.boxes.size());
    for (uint32_t i = 0; i < refs_.size(); ++i) refs_[i] = {input.boxes[i], input.centroids[i], i};
  }

  BuildTree build() {
    const uint32_t n = static_cast<uint32_t>(refs_.size());
    BuildTree tree;
    if (n == 0) return tree;

    // --- Top phase: split the big nodes here, binning on all threads -------
    struct Job {
      uint32_t node;
      Range range;
    };
    // A node left for a job is a leaf placeholder until its subtree is grafted.
    std::vector<Job> jobs;
    tree.nodes.emplace_back();
    const uint32_t top = std::max(n / TOP_SPLIT, 4096u);
    auto scratch = std::make_unique<Bins>();
    build_top_down(tree.nodes, 0, bounds_of(refs_, 0, n, 1),
                   [&](const Range& r, BuildNode& node, uint32_t index) -> ChildTasks<Range> {
                     Range left, right;
                     if (r.count <= top || !split(r, TOP_SLICES, *scratch, left, right)) {
                       jobs.push_back({index, r});  // (a leaf above max_leaf_size cannot happen)
                       return std::nullopt;
                     }
                     node.box = r.box;
                     return std::make_pair(left, right);
                   });

    // --- Subtrees: jobs largest first over the threads, grafted in job order -
    std::stable_sort(jobs.begin(), jobs.end(),
                     [](const Job& a, const Job& b) { return a.range.count > b.range.count; });
    std::vector<std::vector<BuildNode>> parts(jobs.size());
    std::atomic<size_t> next{0};
    auto worker = [&]() {
      for (size_t k; (k = next.fetch_add(1)) < jobs.size();) build_subtree(jobs[k].range, parts[k]);
    };
    {
      std::vector<std::thread> pool;
      for (unsigned t = 1; t < threads_ && jobs.size() > 1; ++t) pool.emplace_back(worker);
      worker();
      for (auto& t : pool) t.join();
    }
    size_t total = tree.nodes.size();
    for (const auto& part : parts) total += part.size();
    tree.nodes.reserve(total);
    for (size_t k = 0; k < jobs.size(); ++k) graft(tree.nodes, jobs[k].node, parts[k]);
    tree.prim_ids.resize(n);
    for (uint32_t i = 0; i < n; ++i) tree.prim_ids[i] = refs_[i].id;
    return tree;
  }

 private:
  // Runs f(s) for every slice s in [0, slices) on up to threads_ threads.
  template <typename F>
  void for_slices(unsigned slices, F f) const {
    const unsigned threads = std::min(threads_, slices);
    auto run = [&](unsigned t) {
      for (unsigned s = t; s < slices; s += threads) f(s);
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(run, t);
    run(0);
    for (auto& t : pool) t.join();
  }

  static uint32_t slice_begin(const Range& r, unsigned slices, unsigned s) {
    return r.first + uint32_t(uint64_t(r.count) * s / slices);
  }

  // Bins r on every axis, in `slices` fixed slices.
  void bin(const Range& r, const Binner& binner, unsigned slices, Bins& out) const {
    if (slices <= 1) return bin_range(refs_.data() + r.first, r.count, binner, out);
    std::vector<Bins> parts(slices);
    for_slices(slices, [&](unsigned s) {
      const uint32_t b = slice_begin(r, slices, s);
      bin_range(refs_.data() + b, slice_begin(r, slices, s + 1) - b, binner, s == 0 ? out : parts[s]);
    });
    for (unsigned s = 1; s < slices; ++s)
      for (int a = 0; a < 3; ++a)
        for (uint32_t k = 0; k < binner.bins; ++k) {
          out[a][k].box.grow(parts[s][a][k].box);
          out[a][k].count += parts[s][a][k].count;
        }
  }

  // The best binned split of r, or a leaf (-1) / object median (-2) decision.
  Split choose(const Range& r, const Binner& binner, unsigned slices, Bins& bins) const {
    const uint32_t n = r.count;
    const bool may_leaf = n == 1 || (r.depth > 1 && n <= max_leaf_);
    const glm::vec3 ce = r.centroids.extent();
    if (n == 1 || r.depth >= MEDIAN_GUARD_DEPTH || std::max(ce.x, std::max(ce.y, ce.z)) <= 0)
      return {may_leaf ? -1 : -2};
    bin(r, binner, slices, bins);
    Split best;
    const uint32_t nb = binner.bins;
    for (int a = 0; a < 3; ++a) {
      if (ce[a] <= 0) continue;
      std::array<float, SAH_BINS> right_area;  // of bins [k, nb), written before read
      std::array<uint32_t, SAH_BINS> right_count;
      Bounds acc;
      uint32_t cnt = 0;
      for (uint32_t k = nb - 1; k > 0; --k) {
        acc.grow(bins[a][k].box);
        cnt += bins[a][k].count;
        right_area[k] = half_area(acc);
        right_count[k] = cnt;
      }
      Bounds left;
      uint32_t lcnt = 0;
      for (uint32_t k = 0; k + 1 < nb; ++k) {  // left = bins [0, k]
        left.grow(bins[a][k].box);
        lcnt += bins[a][k].count;
        if (lcnt == 0 || lcnt == n) continue;
        const double cost = double(half_area(left)) * lcnt + double(right_area[k + 1]) * right_count[k + 1];
        if (cost < best.cost) best = {a, k, cost};
      }
    }
    if (best.axis < 0) return {may_leaf ? -1 : -2};  // all centroids in one bin on every axis
    const double area = half_area(r.box);
    const double split_cost = opt_.traversal_cost * area + opt_.intersection_cost * best.cost;
    if (may_leaf && split_cost >= opt_.intersection_cost * double(n) * area) return {-1};
    return best;
  }

  // Splits r (binned SAH or object median) and partitions its references;
  // false for a leaf.
  bool split(const Range& r, unsigned slices, Bins& scratch, Range& left, Range& right) {
    const Binner binner(r.centroids, r.count);
    const Split s = choose(r, binner, slices, scratch);
    if (s.axis == -1) return false;
    PrimRef* begin = refs_.data() + r.first;
    PrimRef* end = begin + r.count;
    uint32_t count_left = 0;
    auto goes_left = [&binner, a = s.axis, bin = s.bin](const PrimRef& p) { return binner.bin(p.centroid, a) <= bin; };
    if (s.axis >= 0 && slices > 1) {
      partition_sliced(r, slices, goes_left, left, right);
      return true;
    }
    if (s.axis >= 0) {
      count_left = uint32_t(std::partition(begin, end, goes_left) - begin);
    } else {  // object median of the longest centroid axis, ties by primitive id
      const glm::vec3 ce = r.centroids.extent();
      const int a = ce.x >= ce.y && ce.x >= ce.z ? 0 : (ce.y >= ce.z ? 1 : 2);
      count_left = r.count / 2;
      std::nth_element(begin, begin + count_left, end, [a](const PrimRef& x, const PrimRef& y) {
        return x.centroid[a] < y.centroid[a] || (x.centroid[a] == y.centroid[a] && x.id < y.id);
      });
    }
    left = bounds_of(refs_, r.first, count_left, r.depth + 1);
    right = bounds_of(refs_, r.first + count_left, r.count - count_left, r.depth + 1);
    return true;
  }

  // Partitions r in fixed slices (each in place, on the threads), then joins
  // the slices' left parts by rotations; the children's bounds are the
  // unions of the slices' (exact, so independent of the order).
  template <typename Pred>
  void partition_sliced(const Range& r, unsigned slices, Pred goes_left, Range& left, Range& right) {
    std::vector<uint32_t> mid(slices);
    std::vector<Range> lefts(slices), rights(slices);
    for_slices(slices, [&](unsigned s) {
      const uint32_t b = slice_begin(r, slices, s), e = slice_begin(r, slices, s + 1);
      mid[s] = uint32_t(std::partition(refs_.data() + b, refs_.data() + e, goes_left) - refs_.data());
      lefts[s] = bounds_of(refs_, b, mid[s] - b, r.depth + 1);
      rights[s] = bounds_of(refs_, mid[s], e - mid[s], r.depth + 1);
    });
    uint32_t left_end = mid[0];  // [first, left_end) is left, [left_end, slice s) is right
    for (unsigned s = 1; s < slices; ++s) {
      const uint32_t b = slice_begin(r, slices, s);
      std::rotate(refs_.data() + left_end, refs_.data() + b, refs_.data() + mid[s]);
      left_end += mid[s] - b;
    }
    left = {r.first, left_end - r.first, r.depth + 1, {}, {}};
    right = {left_end, r.first + r.count - left_end, r.depth + 1, {}, {}};
    for (unsigned s = 0; s < slices; ++s) {
      left.box.grow(lefts[s].box);
      left.centroids.grow(lefts[s].centroids);
      right.box.grow(rights[s].box);
      right.centroids.grow(rights[s].centroids);
    }
  }

  // Builds the subtree of `root` into `nodes`, its root at nodes[0].
  void build_subtree(const Range& root, std::vector<BuildNode>& nodes) {
    nodes.reserve(2 * size_t(root.count) / std::max(max_leaf_ / 2, 1u) + 1);
    nodes.emplace_back();
    auto scratch = std::make_unique<Bins>();
    build_top_down(nodes, 0, root, [&](const Range& r, BuildNode& node, uint32_t) -> ChildTasks<Range> {
      node.box = r.box;
      Range left, right;
      if (!split(r, 1, *scratch, left, right)) return std::nullopt;
      return std::make_pair(left, right);
    });
  }

  // Copies a subtree built with its root at part[0] into `nodes` at `at`.
  static void graft(std::vector<BuildNode>& nodes, uint32_t at, const std::vector<BuildNode>& part) {
    const uint32_t base = static_cast<uint32_t>(nodes.size()) - 1;  // part index i >= 1 -> base + i
    auto remap = [&](BuildNode n) {
      if (n.count == 0) {
        n.left += base;
        n.right += base;
      }
      return n;
    };
    nodes[at] = remap(part[0]);
    for (size_t i = 1; i < part.size(); ++i) nodes.push_back(remap(part[i]));
  }

  CpuBuildOptions opt_;
  uint32_t max_leaf_;
  unsigned threads_;
  std::vector<PrimRef> refs_;
};

}  // namespace

BuildTree build_sah_binned(const BuildInput& input, const CpuBuildOptions& options) {
  return BinnedBuilder(input, options).build();
}

}  // namespace vkrt::detail
