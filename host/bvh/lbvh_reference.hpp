// CPU reference of every GPU LBVH pass (Karras 2012, "Maximizing Parallelism
// in the Construction of BVHs, Octrees, and k-d Trees"). The GPU output must
// equal these bit for bit: same bounds, codes, order, topology and boxes.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "bvh/bvh.hpp"

namespace vkrt::lbvh {

// Positions as the GPU builder sees them: -0.0 replaced by +0.0 so that
// min/max are unambiguous (GLSL leaves min(-0, +0) undefined).
std::vector<glm::vec3> canonical_positions(std::span<const glm::vec3> positions);

struct SceneBounds {
  Bounds box;           // of all triangle boxes
  Bounds centroids;     // of the triangle box centres
  glm::vec3 scale{0};   // 2^bits_per_axis / centroid extent, correctly rounded; 0 on a flat axis
};

// Box centre of triangle i (the centroid every LBVH pass uses).
glm::vec3 triangle_centroid(std::span<const glm::vec3> positions, uint32_t i);
Bounds triangle_box(std::span<const glm::vec3> positions, uint32_t i);

uint32_t bits_per_axis(uint32_t morton_bits);  // 30 -> 10, 63 -> 21
SceneBounds compute_bounds(std::span<const glm::vec3> positions, uint32_t morton_bits);

// Quantises one centroid coordinate: clamp((c - lo) * scale, 0, 2^bits - 1), truncated.
uint32_t quantize(float c, float lo, float scale, uint32_t bits);
uint64_t interleave(uint32_t x, uint32_t y, uint32_t z, uint32_t bits);  // x in the highest bit of each triple
std::vector<uint64_t> morton_codes(std::span<const glm::vec3> positions, const SceneBounds& bounds,
                                   uint32_t morton_bits);

// Stable sort of (code, primitive index) pairs by code.
void sort_pairs(std::vector<uint64_t>& codes, std::vector<uint32_t>& prims);

// δ(i, j): common prefix length of codes i and j, with the index tie-break
// (key_bits + clz(i ^ j) for equal codes), -1 outside [0, n-1].
// key_bits is the storage width of a key: 32 for 30-bit codes, 64 for 63-bit.
int delta(std::span<const uint64_t> sorted_codes, int64_t i, int64_t j, uint32_t key_bits);

// Karras hierarchy: internal node i (of n-1) with its two children, in the
// node layout (child boxes left empty for fit_boxes), and parent pointers:
// parents[i] for internal node i, parents[n - 1 + k] for leaf k, each
// (parent << 1) | child slot (root: BVH_EMPTY).
struct Topology {
  std::vector<BvhNode> nodes;
  std::vector<uint32_t> parents;
};
Topology karras_topology(std::span<const uint64_t> sorted_codes, uint32_t key_bits);

// The same hierarchy by Apetrei's agglomerative walk (2014; the GPU's
// lbvh_single_pass.comp): from every leaf upwards, each node joins the
// neighbour split with the longer common prefix, and the second child to
// reach a split goes on. Nodes numbered as Karras numbers them, so the
// result equals karras_topology exactly (tested).
Topology agglomerative_topology(std::span<const uint64_t> sorted_codes, uint32_t key_bits);

// Bottom-up boxes: every child box = union of its triangles' boxes.
void fit_boxes(Topology& topology, std::span<const glm::vec3> positions, std::span<const uint32_t> sorted_prims);

// The whole reference build: identical to the GPU LBVH.
Bvh build_reference(std::span<const glm::vec3> positions, uint32_t morton_bits);

}  // namespace vkrt::lbvh
