#include "gpu/grid_build_pass.hpp"

#include <chrono>
#include <vector>

#include "check.hpp"
#include "grid_build.h"
#include "vk/gpu_timer.hpp"

namespace vkrt {

GridBuildPass::GridBuildPass(Context& context) : context_(context) {
  const uint32_t push = sizeof(gpu::GridBuildPush);
  count_ = std::make_unique<ComputePipeline>(context, Kernel::grid_count, 4, push);
  scan_blocks_ = std::make_unique<ComputePipeline>(context, Kernel::grid_scan_blocks, 4, push);
  scan_sums_ = std::make_unique<ComputePipeline>(context, Kernel::grid_scan_sums, 4, push);
  scan_add_ = std::make_unique<ComputePipeline>(context, Kernel::grid_scan_add, 4, push);
  scatter_ = std::make_unique<ComputePipeline>(context, Kernel::grid_scatter, 4, push);
}

GridBuildPass::~GridBuildPass() = default;

GridBuildResult GridBuildPass::build(std::span<const glm::vec3> positions, float lambda) {
  const auto start = std::chrono::steady_clock::now();
  GridBuildResult out;
  out.gpu.accel = Accel::Grid;
  out.frame = grid_frame(positions, lambda);
  const uint32_t n = uint32_t(positions.size() / 3);
  const Grid& g = out.frame;
  out.gpu.cells.lo = glm::vec4(g.lo, 0.0f);
  out.gpu.cells.hi = glm::vec4(g.hi(), 0.0f);
  out.gpu.cells.cell_size = glm::vec4(g.cell_size, 0.0f);
  out.gpu.cells.res = glm::uvec4(g.res, uint32_t(g.cell_count()));
  if (n == 0) {
    out.gpu.nodes = Buffer(context_, 0, STORAGE_USAGE, MemoryKind::DeviceLocal);
    out.gpu.triangles = Buffer(context_, 0, STORAGE_USAGE, MemoryKind::DeviceLocal);
    return out;
  }
  std::vector<uint32_t> ids(n);
  for (uint32_t i = 0; i < n; ++i) ids[i] = i;
  const std::vector<gpu::GpuTriangle> tris = triangles_in_order(positions, ids);
  Buffer input = make_storage_buffer(context_, std::span<const gpu::GpuTriangle>(tris));
  const uint32_t cells = uint32_t(g.cell_count());
  gpu::GridBuildPush push{};
  push.triangle_count = n;
  push.cell_count = cells;
  push.block_count = (cells + gpu::GRID_SCAN_BLOCK - 1) / gpu::GRID_SCAN_BLOCK;
  push.lo = glm::vec4(g.lo, 0.0f);
  push.cell_size = glm::vec4(g.cell_size, 0.0f);
  push.res = glm::uvec4(g.res, 0u);
  push.margin = glm::vec4(grid_margin(g), 0.0f);
  Buffer cell_buffer(context_, uint64_t(cells) * sizeof(gpu::GridCell), STORAGE_USAGE, MemoryKind::DeviceLocal);
  // Per block, the grand total, and the 64-bit total of the count pass.
  Buffer sums(context_, (uint64_t(push.block_count) + 3) * 4, STORAGE_USAGE, MemoryKind::DeviceLocal);
  // Pass 1: count (with the 64-bit total, checked before the 32-bit scan), pass 2: scan.
  GpuTimer timer(context_, 1);
  DescriptorSet count_set = count_->bind({&input, &cell_buffer, &sums, &placeholder_buffer(context_)});
  DescriptorSet blocks_set = scan_blocks_->bind({&input, &cell_buffer, &sums, &placeholder_buffer(context_)});
  DescriptorSet sums_set = scan_sums_->bind({&input, &cell_buffer, &sums, &placeholder_buffer(context_)});
  DescriptorSet add_set = scan_add_->bind({&input, &cell_buffer, &sums, &placeholder_buffer(context_)});
  context_.submit_and_wait([&](VkCommandBuffer cmd) {
    vkCmdFillBuffer(cmd, cell_buffer.get(), 0, VK_WHOLE_SIZE, 0);
    vkCmdFillBuffer(cmd, sums.get(), 0, VK_WHOLE_SIZE, 0);
    compute_barrier(cmd);
    timer.reset(cmd);
    count_->dispatch(cmd, count_set, &push, n, gpu::GRID_BUILD_WORKGROUP_SIZE);
    timer.mark(cmd, "count");
  });
  const std::vector<uint32_t> counted = download<uint32_t>(context_, sums, size_t(push.block_count) + 3);
  const uint64_t wanted = uint64_t(counted[push.block_count + 2]) << 32 | counted[push.block_count + 1];
  if (wanted >= (1ull << 31))
    throw Error("grid: " + std::to_string(wanted) + " triangle references, more than 2^31 (lower --grid-lambda)");
  GpuTimer scan_timer(context_, 1);
  context_.submit_and_wait([&](VkCommandBuffer cmd) {
    scan_timer.reset(cmd);
    scan_blocks_->dispatch(cmd, blocks_set, &push, uint64_t(push.block_count) * gpu::GRID_SCAN_BLOCK,
                           gpu::GRID_SCAN_BLOCK);
    compute_barrier(cmd);
    scan_sums_->dispatch(cmd, sums_set, &push, gpu::GRID_SCAN_BLOCK, gpu::GRID_SCAN_BLOCK);
    compute_barrier(cmd);
    scan_add_->dispatch(cmd, add_set, &push, cells, gpu::GRID_SCAN_BLOCK);
    scan_timer.mark(cmd, "scan");
  });
  out.gpu_ms = timer.total_ms() + scan_timer.total_ms();
  const uint32_t total = download<uint32_t>(context_, sums, size_t(push.block_count) + 1).back();
  out.refs = total;
  // Pass 3: scatter into the triangle array of the references.
  Buffer output(context_, uint64_t(total) * sizeof(gpu::GpuTriangle), STORAGE_USAGE, MemoryKind::DeviceLocal);
  if (total > 0) {
    DescriptorSet scatter_set = scatter_->bind({&input, &cell_buffer, &sums, &output});
    GpuTimer scatter_timer(context_, 1);
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
      scatter_timer.reset(cmd);
      scatter_->dispatch(cmd, scatter_set, &push, n, gpu::GRID_BUILD_WORKGROUP_SIZE);
      scatter_timer.mark(cmd, "scatter");
    });
    out.gpu_ms += scatter_timer.total_ms();
  }
  out.gpu.nodes = std::move(cell_buffer);
  out.gpu.triangles = std::move(output);
  out.gpu.node_count = cells;
  out.gpu.triangle_count = total;
  out.host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace vkrt
