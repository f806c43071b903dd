#include "gpu/gpu_accel.hpp"

#include <bit>

#include "check.hpp"

namespace vkrt {

std::vector<gpu::GpuTriangle> triangles_in_order(std::span<const glm::vec3> positions,
                                                 std::span<const uint32_t> prim_ids) {
  std::vector<gpu::GpuTriangle> out(prim_ids.size());
  for (size_t i = 0; i < prim_ids.size(); ++i) {
    uint32_t prim = prim_ids[i];
    CHECK(3 * size_t(prim) + 2 < positions.size());
    const glm::vec3* p = &positions[3 * size_t(prim)];
    out[i].v0 = glm::vec4(p[0], std::bit_cast<float>(prim));
    out[i].v1 = glm::vec4(p[1], 0.0f);
    out[i].v2 = glm::vec4(p[2], 0.0f);
  }
  return out;
}

std::vector<gpu::GpuTriangle> leaf_ordered_triangles(std::span<const glm::vec3> positions, const Bvh& bvh) {
  return triangles_in_order(positions, bvh.prim_ids);
}

GpuAccel upload_wide_bvh(Context& context, std::span<const glm::vec3> positions, const WideBvh& bvh) {
  GpuAccel out;
  out.accel = bvh.width == 8 ? Accel::Bvh8 : Accel::Bvh4;
  out.node_count = bvh.node_count;
  out.triangle_count = uint32_t(bvh.prim_ids.size());
  out.nodes = make_storage_buffer(context, std::span<const uint32_t>(bvh.words));
  auto triangles = triangles_in_order(positions, bvh.prim_ids);
  out.triangles = make_storage_buffer(context, std::span<const gpu::GpuTriangle>(triangles));
  return out;
}

GpuAccel upload_bvh(Context& context, std::span<const glm::vec3> positions, const Bvh& bvh) {
  GpuAccel out;
  out.node_count = uint32_t(bvh.nodes.size());
  out.triangle_count = uint32_t(bvh.prim_ids.size());
  out.nodes = make_storage_buffer(context, std::span<const BvhNode>(bvh.nodes));
  auto triangles = leaf_ordered_triangles(positions, bvh);
  out.triangles = make_storage_buffer(context, std::span<const gpu::GpuTriangle>(triangles));
  return out;
}

Bvh download_bvh(Context& context, const GpuAccel& gpu_bvh) {
  CHECK_MSG(gpu_bvh.accel == Accel::Bvh2, "download_bvh reads the binary layout only");
  Bvh bvh;
  bvh.nodes = download<BvhNode>(context, gpu_bvh.nodes, gpu_bvh.node_count);
  auto triangles = download<gpu::GpuTriangle>(context, gpu_bvh.triangles, gpu_bvh.triangle_count);
  bvh.prim_ids.resize(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i) bvh.prim_ids[i] = std::bit_cast<uint32_t>(triangles[i].v0.w);
  return bvh;
}

}  // namespace vkrt
