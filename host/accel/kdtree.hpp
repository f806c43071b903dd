// The SAH k-d tree (docs/structures.md): split planes chosen by the
// surface area heuristic (MacDonald & Booth 1990) with the event sweep of
// Wald & Havran, "On building fast kd-trees for ray tracing, and on doing
// that in O(N log N)" (2006): per axis the events (start, end, planar) of
// the triangles' boxes are kept sorted from node to node, triangles that
// straddle a split are clipped to each child (split clipping), and a split
// that cuts off empty space costs (1 - empty_bonus) times its SAH. Traced
// with a stack (traverse_kdtree.glsl) or, with ropes (Popov et al. 2007),
// without one (traverse_kdropes.glsl).
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "accel/accel.hpp"
#include "scene/scene.hpp"
#include "structures.h"

namespace vkrt {

struct KdTree {
  Bounds box;                        // the root cell: the scene's box
  std::vector<gpu::KdNode> nodes;    // depth-first; empty for an empty scene
  std::vector<uint32_t> refs;        // primitive ids, leaf by leaf
  uint32_t max_depth = 0;            // root = 1
  uint32_t leaves = 0, empty_leaves = 0;
};

inline bool kd_is_leaf(const gpu::KdNode& n) { return (n.word & 3u) == gpu::KD_LEAF; }
inline uint32_t kd_axis(const gpu::KdNode& n) { return n.word & 3u; }
inline uint32_t kd_upper(const gpu::KdNode& n) { return n.word >> 2; }  // inner nodes
inline uint32_t kd_count(const gpu::KdNode& n) { return n.word >> 2; }  // leaves
float kd_split(const gpu::KdNode& n);

// Deepest level the build goes to for n triangles (Havran: 8 + 1.3 log2 n),
// at most KD_MAX_DEPTH.
uint32_t kd_depth_limit(uint64_t n);

KdTree build_kdtree(std::span<const glm::vec3> positions, const StructureOptions& options = {});

// Node references in range and each node reached once, depth <= KD_MAX_DEPTH,
// splits inside their cells, every triangle referenced by every leaf whose
// interior it enters (clipped in double) and by at least one leaf. Empty
// when valid.
std::vector<std::string> validate_kdtree(const KdTree& tree, std::span<const glm::vec3> positions);

// The tree with ropes (Popov et al. 2007): every leaf gets its box and, per
// face, the smallest node whose cell holds the whole face on its far side
// (ropes pushed down while the neighbour's split does not cut the face).
std::vector<gpu::KdRopeNode> build_kd_ropes(const KdTree& tree);
// Every rope's cell touches its face and contains it (its face plane bounds
// the cell), leaf boxes equal the tree's cells. Empty when valid.
std::vector<std::string> validate_kd_ropes(const KdTree& tree, std::span<const gpu::KdRopeNode> ropes);

}  // namespace vkrt
