#include "gpu/pose_pass.hpp"

#include <chrono>
#include <cstring>
#include <span>

#include "check.hpp"
#include "triangle.h"
#include "vk/gpu_timer.hpp"

namespace vkrt {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

PosePass::PosePass(Context& context)
    : context_(context),
      vertices_(context, Kernel::pose_vertices, 7, sizeof(gpu::PosePush)),
      gather_(context, Kernel::pose_gather, 6, sizeof(gpu::PosePush)),
      timer_(context, 1) {}

Buffer make_triangle_buffer(Context& context, uint32_t n) {
  return Buffer(context, uint64_t(n) * sizeof(gpu::GpuTriangle), STORAGE_USAGE, MemoryKind::DeviceLocal);
}

PoseInputs PosePass::upload(const Deformation& d) {
  PoseInputs in;
  in.vertices = make_storage_buffer(context_, std::span<const gpu::GpuDeformVertex>(d.vertices));
  in.deltas = make_storage_buffer(context_, std::span<const glm::vec4>(d.deltas));
  in.corners = make_storage_buffer(context_, std::span<const uint32_t>(d.corners));
  in.matrices = Buffer(context_, uint64_t(d.matrix_count) * sizeof(gpu::GpuPoseMatrix), STORAGE_USAGE,
                       MemoryKind::DeviceLocal);
  in.weights = Buffer(context_, uint64_t(d.weight_count) * sizeof(float), STORAGE_USAGE, MemoryKind::DeviceLocal);
  // One staging buffer for both, kept: a frame writes it and copies from it
  // in the command buffer of its dispatches (no allocation, no submit of
  // its own).
  in.weights_offset = (uint64_t(d.matrix_count) * sizeof(gpu::GpuPoseMatrix) + 15) / 16 * 16;
  in.staging = Buffer(context_, in.weights_offset + uint64_t(d.weight_count) * sizeof(float),
                      VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::HostVisible);
  context_.name_object(uint64_t(in.staging.get()), VK_OBJECT_TYPE_BUFFER, "pose staging");
  in.posed = Buffer(context_, uint64_t(d.vertices.size()) * sizeof(glm::vec4), STORAGE_USAGE, MemoryKind::DeviceLocal);
  in.vertex_count = uint32_t(d.vertices.size());
  in.normals = d.normals;
  if (d.normals) {
    in.normal_deltas = make_storage_buffer(context_, std::span<const glm::vec4>(d.normal_deltas));
    in.posed_normals =
        Buffer(context_, uint64_t(d.vertices.size()) * sizeof(glm::vec4), STORAGE_USAGE, MemoryKind::DeviceLocal);
  }
  in.triangle_count = d.triangle_count();
  in.matrix_count = d.matrix_count;
  in.weight_count = d.weight_count;
  return in;
}

PoseTiming PosePass::pose(PoseInputs& in, const DeformPose& pose, const Buffer& triangles, const Buffer* leaf_order,
                          const Buffer* corner_normals) {
  CHECK_MSG(!corner_normals || in.normals, "pose: normals asked of a deformation without them");
  CHECK_MSG(!corner_normals || corner_normals->size() >= uint64_t(in.triangle_count) * 3 * sizeof(glm::vec4),
            "pose: the corner normals' buffer is too small");
  CHECK_MSG(pose.matrices.size() == in.matrix_count && pose.weights.size() == in.weight_count,
            "pose: the pose is not of this deformation");
  CHECK_MSG(triangles.size() >= uint64_t(in.triangle_count) * sizeof(gpu::GpuTriangle), "pose: output too small");
  PoseTiming timing;
  auto start = std::chrono::steady_clock::now();
  if (in.triangle_count == 0) return timing;
  const std::vector<gpu::GpuPoseMatrix> matrices = pose_matrices(pose);
  const std::vector<float> weights = pose_weights(pose);
  const VkDeviceSize matrix_bytes = matrices.size() * sizeof(matrices[0]);
  const VkDeviceSize weight_bytes = weights.size() * sizeof(float);
  auto* staged = static_cast<char*>(in.staging.mapped());
  if (matrix_bytes) std::memcpy(staged, matrices.data(), matrix_bytes);
  if (weight_bytes) std::memcpy(staged + in.weights_offset, weights.data(), weight_bytes);
  timing.upload_ms = ms_since(start);
  const Buffer& none = placeholder_buffer(context_);
  const bool normals = corner_normals != nullptr;
  const DescriptorSet pose_set =
      vertices_.bind({&in.vertices, &in.deltas, &in.matrices, &in.weights, &in.posed,
                      normals ? &in.normal_deltas : &none, normals ? &in.posed_normals : &none});
  const DescriptorSet gather_set =
      gather_.bind({&in.corners, &in.posed, leaf_order ? leaf_order : &none, &triangles,
                    normals ? &in.posed_normals : &none, normals ? corner_normals : &none});
  const gpu::PosePush pose_push{in.vertex_count, 0, normals ? 1u : 0u, 0};
  const gpu::PosePush gather_push{in.triangle_count, leaf_order ? 1u : 0u, normals ? 1u : 0u, 0};
  start = std::chrono::steady_clock::now();
  context_.submit_and_wait([&](VkCommandBuffer cmd) {
    // The host's writes to the staging memory are visible to the copies: a
    // queue submission makes host writes before it available.
    if (matrix_bytes) {
      const VkBufferCopy region{0, 0, matrix_bytes};
      vkCmdCopyBuffer(cmd, in.staging.get(), in.matrices.get(), 1, &region);
    }
    if (weight_bytes) {
      const VkBufferCopy region{in.weights_offset, 0, weight_bytes};
      vkCmdCopyBuffer(cmd, in.staging.get(), in.weights.get(), 1, &region);
    }
    compute_barrier(cmd);
    timer_.reset(cmd);
    vertices_.dispatch(cmd, pose_set, &pose_push, in.vertex_count, gpu::POSE_WORKGROUP_SIZE);
    compute_barrier(cmd);
    gather_.dispatch(cmd, gather_set, &gather_push, in.triangle_count, gpu::POSE_WORKGROUP_SIZE);
    timer_.mark(cmd, "pose");
    compute_barrier(cmd);
  });
  timing.host_ms = ms_since(start);
  timing.gpu_ms = timer_.total_ms();
  return timing;
}

}  // namespace vkrt
