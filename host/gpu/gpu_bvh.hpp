// A BVH on the device, in the layout the traversal reads: nodes
// (shaders/shared/bvh_node.h, or wide_node.h for the wide layouts) and
// triangles in leaf order with their primitive ids (shaders/shared/triangle.h).
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "accel/structure.hpp"
#include "bvh/bvh.hpp"
#include "bvh/bvh_layout.hpp"
#include "bvh/wide_bvh.hpp"
#include "structures.h"
#include "triangle.h"
#include "vk/buffer.hpp"

namespace vkrt {

struct GpuBvh {
  Buffer nodes;
  Buffer triangles;
  uint32_t node_count = 0;
  uint32_t triangle_count = 0;
  BvhLayout layout = BvhLayout::Bvh2;
  // Another acceleration structure in the BVH's place (gpu/build_structure.hpp):
  // its kind (Bvh for a BVH), nodes of its own type (structures.h), triangles
  // in reference order (triangle_count references), and the push constants'
  // scene part (lo, hi, cell_size, res) its kernels read.
  StructureKind structure = StructureKind::Bvh;
  gpu::StructurePush structure_params{};
};

// The triangles prim_ids names, in that order (a structure's references),
// primitive id in v0.w.
std::vector<gpu::GpuTriangle> triangles_in_order(std::span<const glm::vec3> positions,
                                                 std::span<const uint32_t> prim_ids);

// Triangles in the BVH's leaf order, primitive id in v0.w.
std::vector<gpu::GpuTriangle> leaf_ordered_triangles(std::span<const glm::vec3> positions, const Bvh& bvh);

// Uploads a host-built BVH.
GpuBvh upload_bvh(Context& context, std::span<const glm::vec3> positions, const Bvh& bvh);

// Uploads a wide BVH (layout Bvh4 or Bvh8 by its width).
GpuBvh upload_wide_bvh(Context& context, std::span<const glm::vec3> positions, const WideBvh& bvh);

// Reads a binary device BVH back into host form (nodes and prim_ids), e.g. to validate it.
Bvh download_bvh(Context& context, const GpuBvh& gpu_bvh);

}  // namespace vkrt
