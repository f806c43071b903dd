#include "gpu/gpu_bvh.hpp"

#include <bit>

#include "check.hpp"

namespace vkrt {

std::vector<gpu::GpuTriangle> leaf_ordered_triangles(std::span<const glm::vec3> positions, const Bvh& bvh) {
  std::vector<gpu::GpuTriangle> out(bvh.prim_ids.size());
  for (size_t i = 0; i < bvh.prim_ids.size(); ++i) {
    uint32_t prim = bvh.prim_ids[i];
    CHECK(3 * size_t(prim) + 2 < positions.size());
    const glm::vec3* p = &positions[3 * size_t(prim)];
    out[i].v0 = glm::vec4(p[0], std::bit_cast<float>(prim));
    out[i].v1 = glm::vec4(p[1], 0.0f);
    out[i].v2 = glm::vec4(p[2], 0.0f);
  }
  return out;
}

GpuBvh upload_bvh(Context& context, std::span<const glm::vec3> positions, const Bvh& bvh) {
  GpuBvh out;
  out.node_count = uint32_t(bvh.nodes.size());
  out.triangle_count = uint32_t(bvh.prim_ids.size());
  out.nodes = make_storage_buffer(context, std::span<const BvhNode>(bvh.nodes));
  auto triangles = leaf_ordered_triangles(positions, bvh);
  out.triangles = make_storage_buffer(context, std::span<const gpu::GpuTriangle>(triangles));
  return out;
}

Bvh download_bvh(Context& context, const GpuBvh& gpu_bvh) {
  Bvh bvh;
  bvh.nodes = download<BvhNode>(context, gpu_bvh.nodes, gpu_bvh.node_count);
  auto triangles = download<gpu::GpuTriangle>(context, gpu_bvh.triangles, gpu_bvh.triangle_count);
  bvh.prim_ids.resize(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i) bvh.prim_ids[i] = std::bit_cast<uint32_t>(triangles[i].v0.w);
  return bvh;
}

}  // namespace vkrt
