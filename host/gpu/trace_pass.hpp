// The trace pass (shaders/trace.comp): rays in, hits out, with traversal
// counters, for any builder's BVH.
#pragma once
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gpu/gpu_bvh.hpp"
#include "gpu/intersect_tests.hpp"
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

// The traversal: one path per ray, or (binary layout) the lanes of a
// subgroup in packets (traverse_packet.glsl), for coherent rays.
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
  // `tests`: the ray/triangle and ray/box tests of every kernel it runs.
  explicit TracePass(Context& context, IntersectTests tests = {});
  ~TracePass();
  IntersectTests tests() const { return tests_; }

  // Records the dispatch; `stats` must be zeroed before (see trace()).
  void record(VkCommandBuffer cmd, const GpuBvh& bvh, const Buffer& rays, const Buffer& hits,
              const Buffer& stats, uint32_t ray_count, bool any_hit, TraceAccess access = TraceAccess::Bindings,
              TraceKernel kernel = TraceKernel::PerRay);

  // Uploads the rays, traces them and reads the hits back. The packet
  // kernel is for the binary layout only (throws for a wide one).
  TraceResult trace(const GpuBvh& bvh, std::span<const Ray> rays, bool any_hit,
                    TraceAccess access = TraceAccess::Bindings, TraceKernel kernel = TraceKernel::PerRay);

 private:
  ComputePipeline& pipeline(BvhLayout layout, TraceAccess access, TraceKernel kernel);
  Context& context_;
  IntersectTests tests_;
  std::unique_ptr<ComputePipeline> pipelines_[3][2];  // per-ray kernels by BvhLayout and TraceAccess, on first use
  std::unique_ptr<ComputePipeline> packet_pipelines_[2];  // the packet kernel by TraceAccess
  std::vector<DescriptorSet> sets_;  // kept alive until the next record()
};

}  // namespace vkrt
