// The BVH every builder produces and the traversal consumes: plain vectors,
// move-only. The node layout is shaders/shared/bvh_node.h.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "bvh_node.h"
#include "scene/scene.hpp"

namespace vkrt {

using gpu::BvhNode;
using gpu::ChildBox;

struct Bvh {
  std::vector<BvhNode> nodes;      // node 0 holds the root's children; empty if no triangles
  std::vector<uint32_t> prim_ids;  // leaf order -> scene primitive id

  Bvh() = default;
  Bvh(Bvh&&) = default;
  Bvh& operator=(Bvh&&) = default;
  Bvh(const Bvh&) = delete;
  Bvh& operator=(const Bvh&) = delete;
};

// Per-primitive inputs of a builder: boxes and centroids, not meshes.
struct BuildInput {
  std::vector<Bounds> boxes;
  std::vector<glm::vec3> centroids;
};
BuildInput make_build_input(std::span<const glm::vec3> positions);

enum class CpuBuilder { SahSweep, SahBinned, MedianObject, MedianSpatial };

struct CpuBuildOptions {
  uint32_t max_leaf_size = 8;  // a node this small or smaller may become a leaf
  float traversal_cost = 1.0f; // SAH constants, see docs/bvh.md
  float intersection_cost = 1.0f;
  uint32_t threads = 2;         // sah-binned: std::threads; the BVH is the same for any count
};

Bvh build_cpu_bvh(const BuildInput& input, CpuBuilder builder, const CpuBuildOptions& options = {});

namespace detail {

// The CPU builders' temporary binary tree; build_cpu.cpp turns it into the
// BvhNode layout. Node 0 is the root. A node with count > 0 is a leaf over
// prim_ids[first, first + count); otherwise its children are left and right.
struct BuildNode {
  Bounds box;  // exact union of its primitives' boxes
  uint32_t first = 0, count = 0;
  uint32_t left = 0, right = 0;
};

struct BuildTree {
  std::vector<BuildNode> nodes;
  std::vector<uint32_t> prim_ids;
};

// Depth guard shared by the builders (root = depth 1): a node at this depth or
// deeper is split at the object median, which halves N, so a tree over fewer
// than 2^32 primitives ends by depth MEDIAN_GUARD_DEPTH + 32 = BVH_MAX_DEPTH.
inline constexpr uint32_t MEDIAN_GUARD_DEPTH = gpu::BVH_MAX_DEPTH - 32;

// Half the surface area of a box, the SAH builders' area measure.
inline float half_area(const Bounds& b) {
  const glm::vec3 e = b.hi - b.lo;
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

BuildTree build_sah_sweep(const BuildInput& input, const CpuBuildOptions& options);
BuildTree build_sah_binned(const BuildInput& input, const CpuBuildOptions& options);
BuildTree build_object_median(const BuildInput& input, const CpuBuildOptions& options);
BuildTree build_spatial_median(const BuildInput& input, const CpuBuildOptions& options);
Bvh flatten_build_tree(const BuildTree& tree);

}  // namespace detail

}  // namespace vkrt
