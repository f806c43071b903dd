#include "gpu/two_level_accel.hpp"

#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <span>

#include "check.hpp"
#include "gpu/lbvh_builder.hpp"
#include "instance.h"

namespace vkrt {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// A built mesh's nodes moved to start at node `node_offset` and its
// triangles at `tri_offset` of the gathered arrays (bvh_node.h, wide_node.h).
void move_bvh2(std::vector<BvhNode>& nodes, uint32_t node_offset, uint32_t tri_offset) {
  for (BvhNode& n : nodes)
    for (gpu::ChildBox& c : n.child) {
      if (c.count != 0) c.ref += tri_offset;
      else if (c.ref != gpu::BVH_EMPTY) c.ref += node_offset;
    }
}

void move_wide(std::vector<uint32_t>& words, uint32_t node_words, uint32_t node_offset, uint32_t tri_offset) {
  constexpr size_t kImask = 3, kChildBase = 4, kTriBase = 5;  // word offsets (layout_asserts.cpp)
  for (size_t at = 0; at + node_words <= words.size(); at += node_words) {
    if ((words[at + kImask] >> 24) != 0) {
      const uint64_t base = uint64_t(words[at + kChildBase] & gpu::WIDE_CHILD_BASE_MASK) + node_offset;
      if (base > gpu::WIDE_CHILD_BASE_MASK)
        throw Error("two levels: the bottom levels have more than 2^24 wide nodes (the layout's child index); "
                    "use --layout bvh2");
      words[at + kChildBase] = (words[at + kChildBase] & ~gpu::WIDE_CHILD_BASE_MASK) | uint32_t(base);
    }
    words[at + kTriBase] += tri_offset;
  }
}

// `mesh_first`: the first attribute id of the instance's mesh.
gpu::GpuInstance device_instance(const MeshInstance& in, uint32_t root, uint32_t nodes, uint32_t mesh_first) {
  gpu::GpuInstance g{};
  const glm::dmat3 inv = glm::inverse(glm::dmat3(in.object_to_world));  // L^-1; T = column 3 (instance.h)
  for (int r = 0; r < 3; ++r) g.world_to_object[r] = glm::vec4(inv[0][r], inv[1][r], inv[2][r], in.object_to_world[3][r]);
  g.blas_root = root;
  g.blas_nodes = nodes;
  g.prim_offset = in.first_prim - mesh_first;  // modulo 2^32 (instance.h)
  g.flags = mirrors(in.object_to_world) ? gpu::INSTANCE_FLAG_MIRRORED : 0u;
  return g;
}

gpu::GpuInstanceShading instance_shading(const MeshInstance& in) {
  gpu::GpuInstanceShading g{};
  const glm::dmat4& m = in.object_to_world;
  const glm::dmat3 normal = glm::transpose(glm::inverse(glm::dmat3(m)));
  for (int r = 0; r < 3; ++r) {
    g.object_to_world[r] = glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]);
    g.normal_to_world[r] = glm::vec4(normal[0][r], normal[1][r], normal[2][r], 0.0f);
  }
  g.normal_to_world[0].w = mirrors(m) ? 1.0f : 0.0f;
  return g;
}

}  // namespace

uint64_t bottom_level_bytes(const TwoLevelBuild& build) { return layout_bytes(build.accel); }

uint64_t top_level_bytes(const TwoLevelBuild& build) {
  if (!build.accel.top) return 0;
  const AccelTopLevel& top = *build.accel.top;
  return uint64_t(top.node_count) * sizeof(BvhNode) + uint64_t(top.instance_count) * (4 + sizeof(gpu::GpuInstance));
}

namespace {

// The top level's input: each instance of a non-empty mesh, in order, as
// an LBVH input triangle of its world box, its record and its shading
// record. `hide_untraceable`: an instance with a problem (instance_problem:
// a transform animated to scale 0, say) is kept in its slot but never hit
// (no nodes, a point box at its translation); else it is an error.
struct TopLevelInput {
  std::vector<glm::vec3> box_triangles;
  std::vector<gpu::GpuInstance> instances;
  std::vector<gpu::GpuInstanceShading> shading;
  uint32_t hidden = 0;
};

TopLevelInput top_level_input(const InstancedGeometry& geometry, std::span<const MeshInstance> instances,
                              const TwoLevelBuild& build, bool hide_untraceable) {
  const bool shading = build.for_rendering;
  TopLevelInput out;
  const std::vector<uint32_t> mesh_first = geometry.mesh_first_prims();
  for (size_t i = 0; i < instances.size(); ++i) {
    const MeshInstance& in = instances[i];
    CHECK(in.mesh < build.mesh_boxes.size());
    if (build.mesh_nodes[in.mesh] == 0) continue;  // an empty mesh is never hit
    Bounds box;
    if (const std::string problem = instance_problem(build.mesh_boxes[in.mesh], in.object_to_world, &box);
        !problem.empty()) {
      if (!hide_untraceable)
        throw Error("two levels: instance " + std::to_string(i) + " (of mesh " + std::to_string(in.mesh) +
                    ") cannot be traced: " + problem);
      glm::vec3 at = glm::vec3(in.object_to_world[3]);
      if (!std::isfinite(at.x + at.y + at.z) || glm::any(glm::greaterThan(glm::abs(at), glm::vec3(1e18f))))
        at = glm::vec3(0.0f);
      out.box_triangles.insert(out.box_triangles.end(), {at, at, at});
      gpu::GpuInstance hidden = device_instance(MeshInstance{in.mesh, glm::dmat4(1.0), in.first_prim}, 0, 0,
                                                mesh_first[in.mesh]);
      out.instances.push_back(hidden);
      if (shading) out.shading.push_back(instance_shading(MeshInstance{in.mesh, glm::dmat4(1.0), in.first_prim}));
      ++out.hidden;
      continue;
    }
    out.box_triangles.insert(out.box_triangles.end(), {box.lo, box.hi, box.centre()});
    out.instances.push_back(
        device_instance(in, build.mesh_roots[in.mesh], build.mesh_nodes[in.mesh], mesh_first[in.mesh]));
    if (shading) out.shading.push_back(instance_shading(in));
  }
  return out;
}

}  // namespace

void rebuild_top_level(Context& context, const InstancedGeometry& geometry, TwoLevelBuild& build) {
  const auto start = std::chrono::steady_clock::now();
  const TopLevelInput in = top_level_input(geometry, geometry.instances, build, false);
  AccelTopLevel top;
  top.instance_count = uint32_t(in.instances.size());
  build.top_gpu_ms = 0;
  if (!in.instances.empty()) {
    top.instances = make_storage_buffer(context, std::span<const gpu::GpuInstance>(in.instances));
    if (!in.shading.empty())
      top.shading = make_storage_buffer(context, std::span<const gpu::GpuInstanceShading>(in.shading));
    const Buffer input = upload_lbvh_input(context, in.box_triangles);
    build.top_host_ms = ms_since(start);
    LbvhTiming timing;
    LbvhBuffers lbvh = context.per_context<LbvhBuilder>().build(input, top.instance_count, 30,
                                                                 LbvhHierarchy::SinglePass, &timing);
    build.top_host_ms += timing.host_ms;
    build.top_gpu_ms = timing.gpu_ms;
    top.node_count = lbvh.bvh.node_count;
    top.nodes = std::move(lbvh.bvh.nodes);
    top.boxes = std::move(lbvh.bvh.triangles);
  } else {
    build.top_host_ms = ms_since(start);
  }
  build.top_bytes = top.nodes.size() + top.boxes.size() + top.instances.size() + top.shading.size();
  build.accel.top = std::move(top);
}

uint32_t update_top_level(Context& context, const InstancedGeometry& geometry, std::span<const MeshInstance> instances,
                          TwoLevelBuild& build) {
  CHECK_MSG(build.accel.top, "update_top_level: no top level built");
  CHECK_MSG(instances.size() == geometry.instances.size(), "update_top_level: the instances are not the geometry's");
  const auto start = std::chrono::steady_clock::now();
  const TopLevelInput in = top_level_input(geometry, instances, build, true);
  AccelTopLevel& top = *build.accel.top;
  CHECK_MSG(in.instances.size() == top.instance_count, "update_top_level: the instances are not the built ones");
  build.top_gpu_ms = 0;
  if (top.instance_count == 0) {
    build.top_host_ms = ms_since(start);
    return 0;
  }
  upload_bytes(context, top.instances, in.instances.data(), in.instances.size() * sizeof(gpu::GpuInstance));
  if (!in.shading.empty())
    upload_bytes(context, top.shading, in.shading.data(), in.shading.size() * sizeof(gpu::GpuInstanceShading));
  const Buffer input = upload_lbvh_input(context, in.box_triangles);
  build.top_host_ms = ms_since(start);
  LbvhTiming timing;
  const LbvhBuffers lbvh =
      context.per_context<LbvhBuilder>().build(input, top.instance_count, 30, LbvhHierarchy::SinglePass, &timing);
  CHECK(lbvh.bvh.node_count == top.node_count);
  build.top_gpu_ms = timing.gpu_ms;
  const auto copy = std::chrono::steady_clock::now();
  // Into the built buffers: bindings made over them stay valid.
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    VkMemoryBarrier before{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                           VK_ACCESS_TRANSFER_READ_BIT};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &before, 0,
                         nullptr, 0, nullptr);
    const VkBufferCopy nodes{0, 0, top.nodes.size()}, boxes{0, 0, top.boxes.size()};
    vkCmdCopyBuffer(cmd, lbvh.bvh.nodes.get(), top.nodes.get(), 1, &nodes);
    vkCmdCopyBuffer(cmd, lbvh.bvh.triangles.get(), top.boxes.get(), 1, &boxes);
    VkMemoryBarrier after{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_TRANSFER_WRITE_BIT,
                          VK_ACCESS_SHADER_READ_BIT};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &after, 0,
                         nullptr, 0, nullptr);
  });
  build.top_host_ms += timing.host_ms + ms_since(copy);
  return in.hidden;
}

TwoLevelBuild build_two_level(Context& context, const InstancedGeometry& geometry, BuilderKind builder,
                              Accel layout, bool for_rendering) {
  CHECK_MSG(is_bvh(layout), "two levels: the bottom levels are BVHs (bvh2, bvh4 or bvh8)");
  TwoLevelBuild out;
  out.for_rendering = for_rendering;
  const size_t meshes = geometry.meshes.size();
  out.mesh_roots.assign(meshes, 0);
  out.mesh_nodes.assign(meshes, 0);
  out.mesh_boxes.assign(meshes, Bounds{});
  std::vector<bool> used(meshes, false);
  for (const MeshInstance& in : geometry.instances) {
    CHECK(in.mesh < meshes);
    used[in.mesh] = true;
  }

  // --- The bottom levels, one per used mesh, gathered ------------------------
  const uint32_t node_words = layout == Accel::Bvh2 ? uint32_t(sizeof(BvhNode) / 4) : wide_node_words(bvh_width(layout));
  std::vector<uint32_t> node_words_all;
  std::vector<gpu::GpuTriangle> triangles_all;
  uint64_t node_total = 0;
  const std::vector<uint32_t> mesh_first = geometry.mesh_first_prims();
  for (size_t m = 0; m < meshes; ++m) {
    if (!used[m] || geometry.meshes[m].empty()) continue;
    Scene mesh;
    mesh.source = "mesh " + std::to_string(m);
    mesh.positions = geometry.meshes[m];
    mesh.material_ids.assign(mesh.positions.size() / 3, 0);
    out.mesh_boxes[m] = mesh.bounds();
    BuiltBvh built = build_bvh(context, mesh, builder);
    encode_layout(context, mesh, built, layout);
    out.bottom_host_ms += built.host_ms + built.encode_ms;
    out.bottom_gpu_ms += built.gpu_ms;
    const auto gather = std::chrono::steady_clock::now();
    const GpuAccel& g = built.gpu;
    if (node_total + g.node_count >= (uint64_t(1) << 32) || triangles_all.size() + g.triangle_count >= (uint64_t(1) << 32))
      throw Error("two levels: the bottom levels exceed 2^32 nodes or triangles");
    const uint32_t node_offset = uint32_t(node_total), tri_offset = uint32_t(triangles_all.size());
    std::vector<uint32_t> words = download<uint32_t>(context, g.nodes, size_t(g.node_count) * node_words);
    if (layout == Accel::Bvh2) {
      std::vector<BvhNode> nodes(g.node_count);
      std::memcpy(nodes.data(), words.data(), words.size() * 4);
      move_bvh2(nodes, node_offset, tri_offset);
      std::memcpy(words.data(), nodes.data(), words.size() * 4);
    } else {
      move_wide(words, node_words, node_offset, tri_offset);
    }
    node_words_all.insert(node_words_all.end(), words.begin(), words.end());
    std::vector<gpu::GpuTriangle> tris = download<gpu::GpuTriangle>(context, g.triangles, g.triangle_count);
    for (gpu::GpuTriangle& t : tris)  // the mesh's triangle id -> its attribute id
      t.v0.w = glm::uintBitsToFloat(glm::floatBitsToUint(t.v0.w) + mesh_first[m]);
    triangles_all.insert(triangles_all.end(), tris.begin(), tris.end());
    out.mesh_roots[m] = node_offset;
    out.mesh_nodes[m] = g.node_count;
    node_total += g.node_count;
    out.gather_ms += ms_since(gather);
  }
  const auto upload = std::chrono::steady_clock::now();
  out.accel.accel = layout;
  out.accel.node_count = uint32_t(node_total);
  out.accel.triangle_count = uint32_t(triangles_all.size());
  if (!node_words_all.empty()) {
    out.accel.nodes = make_storage_buffer(context, std::span<const uint32_t>(node_words_all));
    out.accel.triangles = make_storage_buffer(context, std::span<const gpu::GpuTriangle>(triangles_all));
  }
  out.gather_ms += ms_since(upload);
  out.bottom_bytes = out.accel.nodes.size() + out.accel.triangles.size();

  // --- The top level ----------------------------------------------------------
  rebuild_top_level(context, geometry, out);
  return out;
}

}  // namespace vkrt
