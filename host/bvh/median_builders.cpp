// Median builders, the simple baselines for the SAH sweep (see e.g. pbrt-v4
// aggregates.cpp, SplitMethod::Middle and SplitMethod::EqualCounts).
//
//  * Object median: split at the median centroid (ties by primitive id) of
//    the axis with the longest centroid extent (std::nth_element). Depth is
//    at most ceil(log2 N) + 1.
//  * Spatial median: split at the middle of the centroid bounds' longest axis;
//    where one side would be empty (coincident centroids, or the middle
//    rounds onto the lower bound) fall back to the object median.
//
// Leaf rule: honours options.max_leaf_size: a node with at most that many
// primitives is a leaf (no cost test), so the medians and the SAH sweep make
// leaves under the same bound. The root is split whenever it has 2 or more
// primitives (the node layout allows an empty child only in a 1-triangle
// root). Depth guard as in sah_sweep.cpp: from MEDIAN_GUARD_DEPTH on the
// spatial median also splits at the object median, so depth <= BVH_MAX_DEPTH.
#include <algorithm>
#include <numeric>

#include "bvh/bvh.hpp"
#include "bvh/top_down_build.hpp"

namespace vkrt::detail {
namespace {

enum class Median { Object, Spatial };

struct Task {
  uint32_t first, count, depth;
};

class MedianBuilder {
 public:
  MedianBuilder(const BuildInput& input, const CpuBuildOptions& options, Median kind)
      : in_(input), kind_(kind), max_leaf_(std::max(options.max_leaf_size, 1u)) {}

  BuildTree build() {
    const uint32_t n = static_cast<uint32_t>(in_.boxes.size());
    if (n == 0) return {};
    tree_.prim_ids.resize(n);
    std::iota(tree_.prim_ids.begin(), tree_.prim_ids.end(), 0u);
    tree_.nodes.emplace_back();
    build_top_down(tree_.nodes, 0, Task{0, n, 1}, 
                   [this](const Task& t, BuildNode& node, uint32_t) { return try_split(t, node); });
    return std::move(tree_);
  }

 private:
  // Sets the node's box; partitions its range into the two children, or
  // leaves it a leaf.
  ChildTasks<Task> try_split(const Task& t, BuildNode& node) {
    uint32_t* ids = tree_.prim_ids.data() + t.first;
    Bounds box, cbox;
    for (uint32_t i = 0; i < t.count; ++i) {
      box.grow(in_.boxes[ids[i]]);
      cbox.grow(in_.centroids[ids[i]]);
    }
    node.box = box;
    if (t.count == 1 || (t.depth > 1 && t.count <= max_leaf_)) return std::nullopt;
    const glm::vec3 e = cbox.extent();
    const int axis = (e.x >= e.y && e.x >= e.z) ? 0 : (e.y >= e.z ? 1 : 2);
    uint32_t left = 0;
    if (kind_ == Median::Spatial && t.depth < MEDIAN_GUARD_DEPTH) {
      const float mid = 0.5f * (cbox.lo[axis] + cbox.hi[axis]);
      uint32_t* m = std::partition(ids, ids + t.count,
                                   [&](uint32_t id) { return in_.centroids[id][axis] < mid; });
      left = static_cast<uint32_t>(m - ids);
    }
    if (left == 0 || left == t.count) left = object_median(ids, t.count, axis);
    return std::make_pair(Task{t.first, left, t.depth + 1}, Task{t.first + left, t.count - left, t.depth + 1});
  }

  uint32_t object_median(uint32_t* ids, uint32_t n, int axis) const {
    const uint32_t half = n / 2;
    std::nth_element(ids, ids + half, ids + n, [&](uint32_t a, uint32_t b) {
      const float ca = in_.centroids[a][axis], cb = in_.centroids[b][axis];
      return ca < cb || (ca == cb && a < b);
    });
    return half;
  }

  const BuildInput& in_;
  Median kind_;
  uint32_t max_leaf_;
  BuildTree tree_;
};

}  // namespace

BuildTree build_object_median(const BuildInput& input, const CpuBuildOptions& options) {
  return MedianBuilder(input, options, Median::Object).build();
}

BuildTree build_spatial_median(const BuildInput& input, const CpuBuildOptions& options) {
  return MedianBuilder(input, options, Median::Spatial).build();
}

}  // namespace vkrt::detail
