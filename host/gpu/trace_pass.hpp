// The trace pass (shaders/trace.comp): rays in, hits out, with traversal
// counters, through any acceleration structure (accel/accel.hpp): one
// kernel per structure and access in the kernel table, one push struct
// (TracePush), one descriptor-set layout (trace_push.h). vkrt trace and
// vkrt bench trace ray files with it; the wavefront renderer
// (render_pass.hpp) traces its ray queues with the same kernels, adding
// the hit info, the queue counts and the alpha test.
#pragma once
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "gpu/gpu_accel.hpp"
#include "gpu/intersect_tests.hpp"
#include "gpu/kernel_cache.hpp"
#include "ray.h"
#include "trace_push.h"
#include "vk/compute_pipeline.hpp"

namespace vkrt {

using gpu::Hit;
using gpu::Ray;
using gpu::TraceStats;

// 64-bit totals of the counters the pass accumulates as lo/hi pairs.
uint64_t nodes_visited(const TraceStats& stats);
uint64_t tris_tested(const TraceStats& stats);

// How the trace kernel reads nodes and triangles: through descriptor
// bindings, or through device addresses (needs Context::device_addresses_enabled()).
enum class TraceAccess { Bindings, Addresses };

// The traversal: one path per ray, or (bvh2) the lanes of a subgroup in
// packets (traverse_packet.glsl), for coherent rays.
enum class TraceKernel { PerRay, Packet };

std::string access_name(TraceAccess access);  // "bindings", "addresses"
std::string kernel_name(TraceKernel kernel);  // "ray", "packet"
TraceKernel parse_kernel(const std::string& name);  // throws listing them
// "bindings", "addresses", or "auto": addresses where the device has them
// (faster on lavapipe, whose descriptor accesses are bounds-checked per
// lane; docs/traversal.md), else bindings. Throws for another name, or for
// "addresses" on a device without bufferDeviceAddress.
TraceAccess parse_access(const std::string& name, const Context& context);
TraceAccess default_access(const Context& context);

// Which pipeline of a structure's trace kernel.
struct TraceVariant {
  TraceAccess access = TraceAccess::Bindings;
  TraceKernel kernel = TraceKernel::PerRay;
  bool alpha_test = false;   // masked and blended materials (the renderer; TraceBuffers::alpha)
  bool track_depth = false;  // TraceHitInfo::depth (the bvh-depth view; BVHs)
  bool two_level = false;    // instances over bottom-level BVHs (GpuAccel::top)
};

// The kernel of a structure and access (the packet kernel: bvh2 only; two
// levels: the BVH layouts, per ray).
Kernel trace_kernel(Accel accel, TraceAccess access, TraceKernel kernel = TraceKernel::PerRay,
                    bool two_level = false);

// The alpha test's material data (the renderer's GpuShading buffers).
struct AlphaTestBuffers {
  const Buffer* material_ids = nullptr;
  const Buffer* materials = nullptr;
  const Buffer* texcoords = nullptr;
  const Buffer* colors = nullptr;
  const Buffer* textures = nullptr;
  const Buffer* texels = nullptr;
  uint32_t flags = 0;  // TRACE_FLAG_ALPHA_TEXTURES, TRACE_FLAG_ALPHA_COLORS
};

// What a trace dispatch reads and writes besides the structure; null:
// unused (a placeholder takes the binding).
struct TraceBuffers {
  const Buffer* rays = nullptr;
  const Buffer* hits = nullptr;
  const Buffer* stats = nullptr;         // TraceStats (or a RenderStats, which begins with one)
  const Buffer* hit_info = nullptr;      // TRACE_FLAG_HIT_INFO
  const Buffer* queue_counts = nullptr;  // TRACE_FLAG_QUEUE
  const Buffer* ray_seeds = nullptr;     // the alpha test
  const AlphaTestBuffers* alpha = nullptr;
};

struct TraceResult {
  std::vector<Hit> hits;
  TraceStats stats{};
  double gpu_ms = 0;  // timestamp time of the dispatch (0 without timestamps)
  double nodes_per_ray() const;
  double tris_per_ray() const;
};

// Records one trace dispatch of the given ray, hit and counter buffers.
using RecordTrace = std::function<void(VkCommandBuffer, const Buffer& rays, const Buffer& hits, const Buffer& stats)>;

// What every trace pass does around its dispatch: uploads the rays, zeroes
// the counters, records the dispatch, times it and reads the hits and
// counters back. No rays: an empty result, no GPU work.
TraceResult run_trace(Context& context, std::span<const Ray> rays, const RecordTrace& record);

class TracePass {
 public:
  // `tests`: the ray/triangle and ray/box tests of every kernel it runs
  // (the BVHs'; the cell structures always trace with the exact pair).
  explicit TracePass(Context& context, IntersectTests tests = {});
  IntersectTests tests() const { return tests_; }

  static LayoutDesc layout_desc();
  DescriptorLayout& layout() { return layout_; }
  // The pipeline a dispatch over `accel` in `variant` runs (KernelCache).
  KernelRequest request(Accel accel, const TraceVariant& variant) const;

  // A descriptor set over the structure (its nodes and triangles bound
  // unless read by address) and `buffers`.
  DescriptorSet bind(const GpuAccel& accel, const TraceBuffers& buffers, TraceAccess access);
  // The push constants of a dispatch of `ray_count` rays over `accel`.
  gpu::TracePush push(const GpuAccel& accel, TraceAccess access, uint32_t ray_count, uint32_t flags) const;

  // Records the dispatch; `stats` must be zeroed before (see trace()).
  void record(VkCommandBuffer cmd, const GpuAccel& accel, const Buffer& rays, const Buffer& hits,
              const Buffer& stats, uint32_t ray_count, bool any_hit, TraceAccess access = TraceAccess::Bindings,
              TraceKernel kernel = TraceKernel::PerRay);

  // Uploads the rays, traces them and reads the hits back. The packet
  // kernel is for the binary layout only (throws for another structure).
  TraceResult trace(const GpuAccel& accel, std::span<const Ray> rays, bool any_hit,
                    TraceAccess access = TraceAccess::Bindings, TraceKernel kernel = TraceKernel::PerRay);

 private:
  Context& context_;
  IntersectTests tests_;
  DescriptorLayout& layout_;
  std::vector<DescriptorSet> sets_;  // kept alive until the next record()
};

}  // namespace vkrt
