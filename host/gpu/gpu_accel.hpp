// An acceleration structure on the device, in the layout its trace kernel
// reads (accel/accel.hpp, shaders/shared/trace_push.h): nodes (bvh_node.h
// for bvh2, wide_node.h for bvh4 and bvh8, structures.h's cells and
// nodes for the others) and triangles in leaf (reference) order with their
// primitive ids (triangle.h).
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "accel/accel.hpp"
#include "bvh/bvh.hpp"
#include "bvh/wide_bvh.hpp"
#include "triangle.h"
#include "vk/buffer.hpp"

namespace vkrt {

// What the cell structures' kernels read besides their buffers
// (TracePush's lo .. res): the grid's or the root cell's box, the grid's
// cell size and cells per axis.
struct AccelCells {
  glm::vec4 lo{0.0f};
  glm::vec4 hi{0.0f};
  glm::vec4 cell_size{0.0f};
  glm::uvec4 res{0u};  // w = the grid's cell count
};

// The top level of a two-level structure (gpu/two_level_accel.hpp): a
// binary BVH over the instances' world boxes, its leaves' boxes in leaf
// order (instance id in v0.w), and the instances (instance.h).
struct AccelTopLevel {
  Buffer nodes;
  Buffer boxes;
  Buffer instances;
  Buffer shading;               // GpuInstanceShading per instance, as `instances` (a build for rendering's; else empty)
  uint32_t node_count = 0;      // 0: no instance, every ray misses
  uint32_t instance_count = 0;  // instances in the top level (those of non-empty meshes)
};

struct GpuAccel {
  Accel accel = Accel::Bvh2;
  Buffer nodes;
  Buffer triangles;
  uint32_t node_count = 0;      // nodes or cells; 0: an empty scene
  uint32_t triangle_count = 0;  // triangles (references) in `triangles`
  AccelCells cells;             // the cell structures'
  // Two levels: `nodes` and `triangles` hold every mesh's bottom level (in
  // the layout `accel`, bvh2, bvh4 or bvh8), `top` the instances over them.
  std::optional<AccelTopLevel> top;
  bool two_level() const { return top.has_value(); }
};

// The triangles prim_ids names, in that order (a structure's references),
// primitive id in v0.w.
std::vector<gpu::GpuTriangle> triangles_in_order(std::span<const glm::vec3> positions,
                                                 std::span<const uint32_t> prim_ids);

// Triangles in the BVH's leaf order, primitive id in v0.w.
std::vector<gpu::GpuTriangle> leaf_ordered_triangles(std::span<const glm::vec3> positions, const Bvh& bvh);

// Uploads a host-built BVH.
GpuAccel upload_bvh(Context& context, std::span<const glm::vec3> positions, const Bvh& bvh);

// Uploads a wide BVH (layout Bvh4 or Bvh8 by its width).
GpuAccel upload_wide_bvh(Context& context, std::span<const glm::vec3> positions, const WideBvh& bvh);

// Reads a binary device BVH back into host form (nodes and prim_ids), e.g. to validate it.
Bvh download_bvh(Context& context, const GpuAccel& gpu_bvh);

}  // namespace vkrt
