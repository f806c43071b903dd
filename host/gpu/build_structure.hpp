// One entry point for every acceleration structure (accel/accel.hpp): the
// BVHs through build_bvh() and encode_layout(), the others built on the
// host (octree, k-d tree, k-d tree with ropes) or the device (grid) and
// uploaded in the layout their kernels read (shaders/shared/structures.h).
// The result's device() is what TracePass traces and RenderPass renders.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "accel/grid.hpp"
#include "accel/kdtree.hpp"
#include "accel/octree.hpp"
#include "accel/accel.hpp"
#include "gpu/build_bvh.hpp"
#include "structures.h"

namespace vkrt {

// What a structure's build measured and how big it is.
struct StructureStats {
  double build_ms = 0;          // wall time of the build (host; GPU builds: submit to finish)
  std::string built_on = "cpu"; // "cpu" or "gpu"
  uint64_t bytes = 0;           // nodes + 4 bytes per reference (BvhMetrics' count for the BVH)
  uint64_t nodes = 0;           // grid cells, tree nodes, BVH nodes
  uint64_t leaves = 0, empty_leaves = 0;
  uint64_t refs = 0;            // triangle references
  uint32_t depth = 0;           // trees: the deepest level (root = 1)
  glm::uvec3 res{0u};           // the grid's cells per axis
  double refs_per_triangle(uint32_t triangles) const { return triangles ? double(refs) / triangles : 0.0; }
};

struct BuiltStructure {
  Accel kind = Accel::None;
  GpuAccel gpu;                 // the cell structures
  std::optional<BuiltBvh> bvh;  // the BVHs: the build, its layout encoded (bvh->gpu)
  // The structure on the device, whichever kind.
  const GpuAccel& device() const { return bvh ? bvh->gpu : gpu; }
  StructureStats stats;
  // The host forms, kept when build_structure was asked to (tests, validators).
  std::optional<Grid> grid;
  std::optional<Octree> octree;
  std::optional<KdTree> kdtree;
  std::vector<gpu::KdRopeNode> ropes;
};

// Builds `kind` over the scene (a BVH with `builder`, in the layout `kind`
// names), uploads it, and fills its stats; keep_host keeps the host form of
// a cell structure.
BuiltStructure build_structure(Context& context, const Scene& scene, Accel kind, BuilderKind builder,
                               const StructureOptions& options = {}, bool keep_host = false);

}  // namespace vkrt
