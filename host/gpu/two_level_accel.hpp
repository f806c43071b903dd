// The two-level structure on the device (docs/bvh.md, "Two levels"): one
// bottom-level BVH per distinct mesh, built by any builder in any BVH
// layout (build_bvh, encode_layout) and gathered into one node and one
// triangle array (child and triangle references moved by each mesh's
// offset, so that a mesh's walk starts at its root); and a top-level binary
// BVH over the instances' world boxes, built on the GPU by the LBVH
// builder. The trace kernels' TRACE_TWO_LEVEL variants walk it
// (traverse_two_level.glsl); a hit names the flattened primitive
// (scene/instances.hpp), so it compares with one level ray by ray.
//
// The top level's input: an instance enters the LBVH builder as the
// triangle (lo, hi, (lo + hi) / 2) of its world box, whose bounding box is
// that box and whose centroid is its centre, so the builder's Morton codes,
// sort, hierarchy and box pass serve instances unchanged (its primitive id
// is the instance id). The boxes are made on the host (instance_world_box).
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "gpu/build_bvh.hpp"
#include "scene/instances.hpp"

namespace vkrt {

struct TwoLevelBuild {
  GpuAccel accel;  // accel.top set
  // Per mesh: its root node and node count in the bottom levels' node
  // array, and its box in its own space.
  std::vector<uint32_t> mesh_roots, mesh_nodes;
  std::vector<Bounds> mesh_boxes;
  // Times, ms: the bottom levels (every mesh's build_bvh and encode_layout,
  // their sums, and gathering them: read back, moved, uploaded), and the
  // top level (instance boxes on the host and upload; the LBVH build).
  double bottom_host_ms = 0, bottom_gpu_ms = 0, gather_ms = 0;
  double top_host_ms = 0, top_gpu_ms = 0;
  // Device bytes of each level's buffers (nodes, triangles or boxes,
  // instances and their shading records), as allocated
  // (bottom/top_level_bytes count as BvhMetrics).
  uint64_t bottom_bytes = 0, top_bytes = 0;
  uint64_t bytes() const { return bottom_bytes + top_bytes; }
  // The instances' shading records made too (AccelTopLevel::shading): a
  // build the renderer shades (build_two_level's `for_rendering`).
  bool for_rendering = false;
  double gpu_ms() const { return bottom_gpu_ms + top_gpu_ms; }
};

// Each level's size as BvhMetrics counts a BVH's (build-stats' "bytes":
// nodes, and 4 bytes per triangle reference); the top level's references
// are its instances, each also a 64-byte record (instance.h).
uint64_t bottom_level_bytes(const TwoLevelBuild& build);
uint64_t top_level_bytes(const TwoLevelBuild& build);

// Builds both levels. `layout`: bvh2, bvh4 or bvh8 (the bottom levels'; the
// top level is binary). Throws for an instance with a problem
// (instance_problem) and for bottom levels beyond the wide layouts' 2^24
// nodes. Meshes no instance uses are not built. `for_rendering`: the
// instances' shading records too (the renderer's; 96 bytes an instance).
TwoLevelBuild build_two_level(Context& context, const InstancedGeometry& geometry, BuilderKind builder,
                              Accel layout, bool for_rendering = false);

// The same for the same instances at new transforms (an animation's rigid
// motion, each frame: `instances` are geometry.instances with other
// object_to_world), into the built top level's own buffers, so that
// descriptor sets over them stay valid. An instance whose transform cannot
// be traced at this frame (instance_problem: scaled to 0, say) is not hit
// until it can; returns how many such. Times in build.top_host_ms (the
// whole step's wall time) and top_gpu_ms.
uint32_t update_top_level(Context& context, const InstancedGeometry& geometry, std::span<const MeshInstance> instances,
                          TwoLevelBuild& build);

// Rebuilds the top level for the instances' current transforms (rigid
// motion: the bottom levels stay), with the instances' shading records
// (AccelTopLevel::shading) in the same order.
void rebuild_top_level(Context& context, const InstancedGeometry& geometry, TwoLevelBuild& build);

}  // namespace vkrt
