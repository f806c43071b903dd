#include "gpu/render_pass.hpp"

#include "check.hpp"
#include "render.spv.h"
#include "vk/gpu_timer.hpp"

namespace vkrt {

GpuShading upload_shading(Context& context, const Scene& scene) {
  std::vector<gpu::GpuMaterial> materials;
  for (const Material& m : scene.materials) materials.push_back({m.base_color});
  if (materials.empty()) materials.push_back({glm::vec4(1.0f)});
  GpuShading out;
  out.material_ids = make_storage_buffer(context, std::span<const uint32_t>(scene.material_ids));
  out.materials = make_storage_buffer(context, std::span<const gpu::GpuMaterial>(materials));
  return out;
}

RenderPass::RenderPass(Context& context)
    : context_(context), pipeline_(context, render_spv, 7, sizeof(gpu::RenderPush)) {}

RenderOutput RenderPass::render(const GpuBvh& bvh, const GpuShading& shading, const gpu::RenderPush& push) {
  size_t pixels = size_t(push.width) * push.height;
  if (push.width == 0 || push.height == 0 || pixels > (size_t(1) << 28))
    throw Error("image size " + std::to_string(push.width) + "x" + std::to_string(push.height) +
                " is out of range (1 to 2^28 pixels)");
  Buffer color(context_, pixels * sizeof(glm::vec4), STORAGE_USAGE, MemoryKind::DeviceLocal);
  Buffer hits(context_, pixels * sizeof(gpu::Hit), STORAGE_USAGE, MemoryKind::DeviceLocal);
  Buffer stats(context_, sizeof(gpu::TraceStats), STORAGE_USAGE, MemoryKind::DeviceLocal);
  DescriptorSet set = pipeline_.bind(
      {&bvh.nodes, &bvh.triangles, &shading.material_ids, &shading.materials, &color, &hits, &stats});
  GpuTimer timer(context_, 1);
  context_.submit_and_wait([&](VkCommandBuffer cmd) {
    vkCmdFillBuffer(cmd, stats.get(), 0, VK_WHOLE_SIZE, 0);
    compute_barrier(cmd);
    timer.reset(cmd);
    pipeline_.dispatch(cmd, set, &push, pixels, gpu::RENDER_WORKGROUP_SIZE);
    timer.mark(cmd, "render");
  });
  RenderOutput out;
  out.gpu_ms = timer.total_ms();
  out.image.width = push.width;
  out.image.height = push.height;
  out.image.pixels = download<glm::vec4>(context_, color, pixels);
  out.hits = download<gpu::Hit>(context_, hits, pixels);
  out.stats = download<gpu::TraceStats>(context_, stats, 1)[0];
  return out;
}

}  // namespace vkrt
