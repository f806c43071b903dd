#include "gpu/wide_encode_pass.hpp"

#include <bit>
#include <chrono>
#include <cstddef>
#include <cstring>

#include "check.hpp"
#include "vk/gpu_timer.hpp"
#include "wide_encode.h"

namespace vkrt {

WideEncodePass::WideEncodePass(Context& context) : context_(context) {}
WideEncodePass::~WideEncodePass() = default;

WideEncodeResult WideEncodePass::encode(const GpuAccel& binary, uint32_t width) {
  CHECK_MSG(binary.accel == Accel::Bvh2, "WideEncodePass: the input must be the binary layout");
  CHECK_MSG(width == 4 || width == 8, "WideEncodePass: width must be 4 or 8");
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<ComputePipeline>& pipeline = pipelines_[width == 8 ? 1 : 0];
  if (!pipeline)
    pipeline = std::make_unique<ComputePipeline>(
        context_, width == 8 ? Kernel::wide_encode8 : Kernel::wide_encode4,
        7, sizeof(gpu::WideEncodePush));
  WideEncodeResult out;
  out.gpu.accel = width == 8 ? Accel::Bvh8 : Accel::Bvh4;
  out.gpu.triangle_count = binary.triangle_count;
  const size_t words = wide_node_words(width);
  // A wide node takes at least one binary node (the root takes node 0, each
  // internal child its own), so the binary node count bounds both arrays.
  const size_t max_nodes = std::max<size_t>(1, binary.node_count);
  out.gpu.nodes = Buffer(context_, max_nodes * words * 4, STORAGE_USAGE, MemoryKind::DeviceLocal);
  out.gpu.triangles =
      Buffer(context_, std::max<size_t>(1, binary.triangle_count) * sizeof(gpu::GpuTriangle), STORAGE_USAGE,
             MemoryKind::DeviceLocal);
  context_.name_object(uint64_t(out.gpu.nodes.get()), VK_OBJECT_TYPE_BUFFER, "wide BVH nodes");
  context_.name_object(uint64_t(out.gpu.triangles.get()), VK_OBJECT_TYPE_BUFFER, "wide BVH triangles");
  if (binary.node_count == 0) {  // an empty scene: no nodes
    out.host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
  }
  Buffer work[2] = {Buffer(context_, max_nodes * 8, STORAGE_USAGE, MemoryKind::DeviceLocal),
                    Buffer(context_, max_nodes * 8, STORAGE_USAGE, MemoryKind::DeviceLocal)};
  Buffer counters(context_, sizeof(gpu::WideEncodeCounters), STORAGE_USAGE, MemoryKind::DeviceLocal);
  Buffer readback(context_, sizeof(gpu::WideEncodeCounters), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::HostVisible);
  const gpu::WideEncodeCounters initial{1u, 0u, 0u, 0u};  // node 0 is the root
  const uint32_t root_work[2] = {0u, 0u};                 // binary node 0's children -> wide node 0
  GpuTimer timer(context_, 1);
  uint32_t count = 1;
  for (uint32_t level = 0; count > 0; ++level) {
    if (level >= gpu::BVH_MAX_DEPTH)
      throw Error("wide BVH deeper than " + std::to_string(gpu::BVH_MAX_DEPTH) + " levels");
    const Buffer& in = work[level % 2];
    const Buffer& next = work[(level + 1) % 2];
    DescriptorSet set = pipeline->bind({&binary.nodes, &binary.triangles, &out.gpu.nodes, &out.gpu.triangles, &in,
                                        &next, &counters});
    gpu::WideEncodePush push{count, 0u, 0u, 0u};
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
      if (level == 0) {
        vkCmdUpdateBuffer(cmd, counters.get(), 0, sizeof initial, &initial);
        vkCmdUpdateBuffer(cmd, in.get(), 0, sizeof root_work, root_work);
      } else {
        vkCmdFillBuffer(cmd, counters.get(), offsetof(gpu::WideEncodeCounters, next_work), 4, 0);
      }
      compute_barrier(cmd);
      timer.reset(cmd);
      pipeline->dispatch(cmd, set, &push, count, gpu::WIDE_ENCODE_WORKGROUP_SIZE);
      timer.mark(cmd, "wide_encode");
      compute_barrier(cmd);
      VkBufferCopy copy{0, 0, sizeof(gpu::WideEncodeCounters)};
      vkCmdCopyBuffer(cmd, counters.get(), readback.get(), 1, &copy);
      host_read_barrier(cmd);
    });
    out.gpu_ms += timer.total_ms();
    gpu::WideEncodeCounters c;
    std::memcpy(&c, readback.mapped(), sizeof c);
    if (c.error & gpu::WIDE_ENCODE_ERROR_LEAF_TOO_LARGE)
      throw Error("GPU wide encoder: a leaf holds more than 8 triangles (the host encoder cuts it)");
    if (c.error & gpu::WIDE_ENCODE_ERROR_OFFSETS)
      throw Error("GPU wide encoder: a node's leaf offsets exceed 5 bits, or 2^24 nodes (the host encoder groups)");
    out.gpu.node_count = c.nodes;
    out.depth = level + 1;
    count = c.next_work;
    if (count == 0) CHECK_MSG(c.triangles == binary.triangle_count, "GPU wide encoder: triangles lost");
  }
  out.host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

WideBvh download_wide_bvh(Context& context, const GpuAccel& gpu, uint32_t depth) {
  CHECK_MSG(gpu.accel != Accel::Bvh2, "download_wide_bvh reads a wide layout");
  WideBvh w;
  w.width = bvh_width(gpu.accel);
  w.node_count = gpu.node_count;
  w.max_depth = depth;
  w.words = download<uint32_t>(context, gpu.nodes, size_t(gpu.node_count) * wide_node_words(w.width));
  const auto triangles = download<gpu::GpuTriangle>(context, gpu.triangles, gpu.triangle_count);
  w.prim_ids.resize(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i) w.prim_ids[i] = std::bit_cast<uint32_t>(triangles[i].v0.w);
  return w;
}

}  // namespace vkrt
