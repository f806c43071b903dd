#include "gpu/lbvh_builder.hpp"

#include <chrono>
#include <numeric>

#include "bvh/lbvh_reference.hpp"
#include "check.hpp"
#include "hploc.h"

namespace vkrt {

Buffer upload_lbvh_input(Context& context, std::span<const glm::vec3> positions) {
  std::vector<glm::vec3> canonical = lbvh::canonical_positions(positions);
  Bvh scene_order;  // the identity order: triangle i is primitive i
  scene_order.prim_ids.resize(canonical.size() / 3);
  std::iota(scene_order.prim_ids.begin(), scene_order.prim_ids.end(), 0u);
  auto triangles = leaf_ordered_triangles(canonical, scene_order);
  return make_storage_buffer(context, std::span<const gpu::GpuTriangle>(triangles));
}

LbvhBuilder::LbvhBuilder(Context& context)
    : context_(context), bounds_(context), morton_(context), sort_(context), karras_(context), fit_(context),
      single_pass_(context), hploc_(context), collapse_(context) {}

std::vector<PipelineDesc> LbvhBuilder::pipelines(uint32_t morton_bits, LbvhHierarchy hierarchy,
                                                 uint32_t max_leaf_size) const {
  std::vector<const ComputePipeline*> used = {&bounds_.reduce().usual(), &bounds_.finalize(), &morton_.pipeline().usual()};
  for (const ComputePipeline* p : sort_.pipelines(morton_bits > 32)) used.push_back(p);
  switch (hierarchy) {
    case LbvhHierarchy::SinglePass: used.push_back(&single_pass_.pipeline().usual()); break;
    case LbvhHierarchy::Karras:
      used.push_back(&karras_.pipeline().usual());
      used.push_back(&fit_.pipeline().usual());
      break;
    case LbvhHierarchy::Hploc:
      used.push_back(&hploc_.pipeline().usual());
      if (max_leaf_size > 1) used.push_back(&collapse_.pipeline().usual());
      break;
  }
  std::vector<PipelineDesc> out;
  for (const ComputePipeline* p : used) out.push_back(describe(*p));
  return out;
}

uint64_t LbvhBuilder::device_bytes(uint32_t n, uint32_t morton_bits, LbvhHierarchy hierarchy,
                                   uint32_t max_leaf_size) const {
  const bool keys64 = morton_bits == 63;
  const uint64_t internal = n > 1 ? n - 1 : n, N = n;
  uint64_t bytes = sizeof(gpu::LbvhBounds) + N * (keys64 ? 8 : 4) + N * 4;           // bounds, keys, values
  bytes += 2 * N * RadixSort::pair_bytes(keys64) + sort_.scratch_bytes(n);           // the sort's scratch
  bytes += (n > 0 ? 2 * N - 1 : 0) * 4 + internal * 4;                               // parents, counters
  bytes += internal * sizeof(BvhNode) + N * sizeof(gpu::GpuTriangle);                // the BVH
  if (hierarchy == LbvhHierarchy::Hploc && n > 1)
    bytes += (N - 1) * sizeof(gpu::HplocSplit) + N * sizeof(gpu::HplocCluster) + 4;  // splits, clusters, counter
  if (max_leaf_size > 1 && n > 2)  // the collapse's records and the collapsed tree
    bytes += (N - 1) * sizeof(gpu::LbvhCollapseNode) + (N - 1) * sizeof(BvhNode) + N * sizeof(gpu::GpuTriangle);
  return bytes;
}

LbvhBuffers LbvhBuilder::build(const Buffer& input, uint32_t n, uint32_t morton_bits, LbvhHierarchy hierarchy,
                               LbvhTiming* timing, LbvhStage stop_after, uint32_t max_leaf_size) {
  CHECK_MSG(max_leaf_size >= 1 && (max_leaf_size == 1 || hierarchy == LbvhHierarchy::Hploc),
            "leaf collapse: H-PLOC trees only");
  CHECK(morton_bits == 30 || morton_bits == 63);
  CHECK_MSG(stop_after != LbvhStage::Karras || hierarchy == LbvhHierarchy::Karras,
            "LbvhStage::Karras: only the Karras hierarchy has that stage");
  bool keys64 = morton_bits == 63;
  uint32_t internal = n > 1 ? n - 1 : n;  // node 0 exists for n = 1 (one leaf, one empty child)
  auto storage = [&](uint64_t bytes) { return Buffer(context_, bytes, STORAGE_USAGE, MemoryKind::DeviceLocal); };

  LbvhBuffers b;
  b.bounds = storage(sizeof(gpu::LbvhBounds));
  b.keys = storage(uint64_t(n) * (keys64 ? 8 : 4));
  b.values = storage(uint64_t(n) * 4);
  b.sort = sort_.make_scratch(n, keys64);
  b.parents = storage(uint64_t(n > 0 ? 2 * n - 1 : 0) * 4);
  b.counters = storage(uint64_t(internal) * 4);
  b.bvh.nodes = storage(uint64_t(internal) * sizeof(BvhNode));
  b.bvh.triangles = storage(uint64_t(n) * sizeof(gpu::GpuTriangle));
  b.bvh.node_count = internal;
  if (hierarchy == LbvhHierarchy::Hploc && n > 1) {
    b.hploc_splits = storage(uint64_t(n - 1) * sizeof(gpu::HplocSplit));
    b.hploc_clusters = storage(uint64_t(n) * sizeof(gpu::HplocCluster));
    b.hploc_node_counter = storage(4);
  }
  const bool collapse = max_leaf_size > 1 && n > 2 && stop_after == LbvhStage::Complete;
  GpuAccel collapsed;
  if (collapse) {
    b.collapse_nodes = storage(uint64_t(n - 1) * sizeof(gpu::LbvhCollapseNode));
    collapsed.nodes = storage(uint64_t(n - 1) * sizeof(BvhNode));
    collapsed.triangles = storage(uint64_t(n) * sizeof(gpu::GpuTriangle));
  }
  b.bvh.triangle_count = n;
  if (n == 0) return b;

  GpuTimer timer(context_, 8 + RadixSort::MAX_TIMER_MARKS);
  std::vector<DescriptorSet> sets;
  auto start = std::chrono::steady_clock::now();
  context_.submit_and_wait([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    // ---- bounds and Morton codes ----
    bounds_.record(cmd, input, b.bounds, n, morton_bits, sets);
    timer.mark(cmd, "bounds");
    compute_barrier(cmd);
    morton_.record(cmd, input, b.bounds, b.keys, b.values, n, morton_bits, sets);
    timer.mark(cmd, "morton");
    if (stop_after == LbvhStage::Morton) return;
    // ---- sort (marks sort.*), then hierarchy and boxes ----
    compute_barrier(cmd);
    sort_.record(cmd, b.keys, b.values, b.sort, n, morton_bits, &timer);
    if (stop_after == LbvhStage::Sort) return;
    compute_barrier(cmd);
    if (hierarchy == LbvhHierarchy::Hploc) {
      if (n == 1) {  // nothing to merge: the single pass writes the one-leaf root
        single_pass_.record(cmd, b.keys, input, b.values, b.bvh.nodes, b.parents, b.counters, b.bvh.triangles, n,
                            morton_bits, sets);
      } else {
        hploc_.record(cmd, b.keys, input, b.values, b.bvh.nodes, b.parents, b.hploc_splits, b.hploc_clusters,
                      b.bvh.triangles, b.hploc_node_counter, n, morton_bits, sets);
      }
      timer.mark(cmd, "hploc");
      compute_barrier(cmd);
      if (collapse) {
        collapse_.record(cmd, b.bvh.nodes, b.bvh.triangles, b.parents, b.counters, b.collapse_nodes,
                         collapsed.nodes, collapsed.triangles, n, max_leaf_size, sets);
        timer.mark(cmd, "collapse");
      }
      return;
    }
    if (hierarchy == LbvhHierarchy::SinglePass) {
      single_pass_.record(cmd, b.keys, input, b.values, b.bvh.nodes, b.parents, b.counters, b.bvh.triangles, n,
                          morton_bits, sets);
      timer.mark(cmd, "single_pass");
      compute_barrier(cmd);
      return;
    }
    karras_.record(cmd, b.keys, b.bvh.nodes, b.parents, n, morton_bits, sets);
    timer.mark(cmd, "karras");
    if (stop_after == LbvhStage::Karras) return;
    compute_barrier(cmd);
    fit_.record(cmd, input, b.values, b.parents, b.bvh.nodes, b.counters, b.bvh.triangles, n, sets);
    timer.mark(cmd, "fit_boxes");
    compute_barrier(cmd);
  });
  if (timing) {
    timing->host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    timing->passes = timer.pass_ms();
    timing->gpu_ms = timer.total_ms();
  }
  if (collapse) {  // the collapsed tree replaces the binary one; its node count is kept(root)
    gpu::LbvhCollapseNode root;
    download_bytes(context_, b.collapse_nodes, &root, sizeof(root));
    collapsed.node_count = root.result.y;
    collapsed.triangle_count = n;
    b.uncollapsed = std::move(b.bvh);
    b.bvh = std::move(collapsed);
  }
  return b;
}

}  // namespace vkrt
