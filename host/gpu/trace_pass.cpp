#include "gpu/trace_pass.hpp"

#include "check.hpp"
#include "vk/gpu_timer.hpp"
#include "util/nearest_name.hpp"

namespace vkrt {

std::string access_name(TraceAccess access) { return access == TraceAccess::Addresses ? "addresses" : "bindings"; }

std::string kernel_name(TraceKernel kernel) { return kernel == TraceKernel::Packet ? "packet" : "ray"; }

TraceKernel parse_kernel(const std::string& name) {
  if (name == "ray") return TraceKernel::PerRay;
  if (name == "packet") return TraceKernel::Packet;
  throw Error("--kernel: " + unknown_name_message("kernel", name, {"ray", "packet"}));
}

TraceAccess default_access(const Context& context) {
  return context.device_addresses_enabled() ? TraceAccess::Addresses : TraceAccess::Bindings;
}

TraceAccess parse_access(const std::string& name, const Context& context) {
  if (name == "auto") return default_access(context);
  if (name == "bindings") return TraceAccess::Bindings;
  if (name == "addresses") {
    if (!context.device_addresses_enabled())
      throw Error("--access addresses: " + context.info().name + " has no bufferDeviceAddress (use bindings)");
    return TraceAccess::Addresses;
  }
  throw Error("--access: " + unknown_name_message("access", name, {"auto", "bindings", "addresses"}));
}

uint64_t nodes_visited(const TraceStats& stats) {
  return (uint64_t(stats.nodes_visited_hi) << 32) | stats.nodes_visited_lo;
}

uint64_t tris_tested(const TraceStats& stats) { return (uint64_t(stats.tris_tested_hi) << 32) | stats.tris_tested_lo; }

double TraceResult::nodes_per_ray() const { return hits.empty() ? 0 : double(nodes_visited(stats)) / hits.size(); }

double TraceResult::tris_per_ray() const { return hits.empty() ? 0 : double(tris_tested(stats)) / hits.size(); }

Kernel trace_kernel(Accel accel, TraceAccess access, TraceKernel kernel, bool two_level) {
  const bool a = access == TraceAccess::Addresses;
  if (two_level) {
    if (kernel == TraceKernel::Packet) throw Error("the packet kernel traces one level only, not two");
    switch (accel) {
      case Accel::Bvh2: return a ? Kernel::trace_bvh2_two_level_address : Kernel::trace_bvh2_two_level;
      case Accel::Bvh4: return a ? Kernel::trace_bvh4_two_level_address : Kernel::trace_bvh4_two_level;
      case Accel::Bvh8: return a ? Kernel::trace_bvh8_two_level_address : Kernel::trace_bvh8_two_level;
      default: throw Error("two levels have BVH bottom levels (bvh2, bvh4, bvh8), not " + accel_name(accel));
    }
  }
  if (kernel == TraceKernel::Packet) {
    if (accel != Accel::Bvh2) throw Error("the packet kernel traces the bvh2 layout only, not " + accel_name(accel));
    return a ? Kernel::trace_bvh2_packet_address : Kernel::trace_bvh2_packet;
  }
  switch (accel) {
    case Accel::None: return a ? Kernel::trace_none_address : Kernel::trace_none;
    case Accel::Grid: return a ? Kernel::trace_grid_address : Kernel::trace_grid;
    case Accel::Octree: return a ? Kernel::trace_octree_address : Kernel::trace_octree;
    case Accel::KdTree: return a ? Kernel::trace_kdtree_address : Kernel::trace_kdtree;
    case Accel::KdRopes: return a ? Kernel::trace_kdropes_address : Kernel::trace_kdropes;
    case Accel::Bvh2: return a ? Kernel::trace_bvh2_address : Kernel::trace_bvh2;
    case Accel::Bvh4: return a ? Kernel::trace_bvh4_address : Kernel::trace_bvh4;
    case Accel::Bvh8: return a ? Kernel::trace_bvh8_address : Kernel::trace_bvh8;
  }
  throw Error("an acceleration structure without a trace kernel");
}

LayoutDesc TracePass::layout_desc() {
  return {"trace", std::vector<VkDescriptorType>(gpu::TRACE_BINDINGS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER), {},
          uint32_t(sizeof(gpu::TracePush))};
}

TracePass::TracePass(Context& context, IntersectTests tests)
    : context_(context), tests_(tests), layout_(kernel_cache(context).layout(layout_desc())) {}

KernelRequest TracePass::request(Accel accel, const TraceVariant& variant) const {
  // The cell structures trace with the exact tests whatever tests_ says
  // (traverse_cells.glsl); every request names all four constants, so
  // that a pipeline is one cache entry whichever way it is asked for.
  const IntersectTests tests = is_bvh(accel) ? tests_ : IntersectTests{};
  const auto t = tests.constants();
  return {&layout_,
          trace_kernel(accel, variant.access, variant.kernel, variant.two_level),
          {t[0], t[1], {gpu::TRACE_SPEC_ALPHA_TEST, variant.alpha_test ? 1u : 0u},
           {gpu::TRACE_SPEC_TRACK_DEPTH, variant.track_depth ? 1u : 0u}}};
}

DescriptorSet TracePass::bind(const GpuAccel& accel, const TraceBuffers& b, TraceAccess access) {
  if (access == TraceAccess::Addresses && !context_.device_addresses_enabled())
    throw Error("trace through device addresses: the device has no bufferDeviceAddress");
  const Buffer& placeholder = placeholder_buffer(context_);
  auto or_placeholder = [&](const Buffer* buffer) { return buffer && buffer->size() ? buffer : &placeholder; };
  // Through addresses the node and triangle bindings are unused: a
  // placeholder takes them (the structure may exceed maxStorageBufferRange).
  const bool addressed = access == TraceAccess::Addresses;
  const AlphaTestBuffers none;
  const AlphaTestBuffers& alpha = b.alpha ? *b.alpha : none;
  CHECK_MSG(b.rays && b.hits && b.stats, "a trace needs rays, hits and counters");
  Binding bindings[] = {addressed ? &placeholder : or_placeholder(&accel.nodes),
                        addressed ? &placeholder : or_placeholder(&accel.triangles),
                        b.rays,
                        b.hits,
                        b.stats,
                        or_placeholder(b.hit_info),
                        or_placeholder(b.queue_counts),
                        or_placeholder(b.ray_seeds),
                        or_placeholder(alpha.material_ids),
                        or_placeholder(alpha.materials),
                        or_placeholder(alpha.texcoords),
                        or_placeholder(alpha.colors),
                        or_placeholder(alpha.textures),
                        or_placeholder(alpha.texels),
                        accel.top ? or_placeholder(&accel.top->nodes) : &placeholder,
                        accel.top ? or_placeholder(&accel.top->boxes) : &placeholder,
                        accel.top ? or_placeholder(&accel.top->instances) : &placeholder};
  static_assert(std::size(bindings) == gpu::TRACE_BINDINGS);
  return layout_.allocate(std::span<const Binding>(bindings));
}

gpu::TracePush TracePass::push(const GpuAccel& accel, TraceAccess access, uint32_t ray_count, uint32_t flags) const {
  gpu::TracePush p{};
  p.ray_count = ray_count;
  p.node_count = accel.node_count;
  p.flags = flags;
  p.triangle_count = accel.triangle_count;
  if (access == TraceAccess::Addresses) {
    if (accel.nodes.size()) p.nodes_address = accel.nodes.address_words();
    if (accel.triangles.size()) p.triangles_address = accel.triangles.address_words();
  }
  if (accel.top) p.instance_node_count = accel.top->node_count;
  p.lo = accel.cells.lo;
  p.hi = accel.cells.hi;
  p.cell_size = accel.cells.cell_size;
  p.res = accel.cells.res;
  return p;
}

void TracePass::record(VkCommandBuffer cmd, const GpuAccel& accel, const Buffer& rays, const Buffer& hits,
                       const Buffer& stats, uint32_t ray_count, bool any_hit, TraceAccess access,
                       TraceKernel kernel) {
  if (kernel == TraceKernel::Packet && !context_.info().subgroup_vote)
    throw Error("the packet kernel needs subgroup vote operations, which " + context_.info().name + " lacks");
  TraceVariant variant;
  variant.access = access;
  variant.kernel = kernel;
  variant.two_level = accel.two_level();
  ComputePipeline& p = kernel_cache(context_).get(request(accel.accel, variant));
  sets_.clear();
  TraceBuffers buffers;
  buffers.rays = &rays;
  buffers.hits = &hits;
  buffers.stats = &stats;
  sets_.push_back(bind(accel, buffers, access));
  const gpu::TracePush push_constants = push(accel, access, ray_count, any_hit ? gpu::TRACE_FLAG_ANY_HIT : 0u);
  p.dispatch(cmd, sets_.back(), &push_constants, ray_count, gpu::TRACE_WORKGROUP_SIZE);
}

TraceResult run_trace(Context& context, std::span<const Ray> rays, const RecordTrace& record) {
  TraceResult result;
  if (rays.empty()) return result;
  Buffer ray_buffer = make_storage_buffer(context, rays);
  Buffer hit_buffer(context, rays.size() * sizeof(Hit), STORAGE_USAGE, MemoryKind::DeviceLocal);
  Buffer stats_buffer(context, sizeof(TraceStats), STORAGE_USAGE, MemoryKind::DeviceLocal);
  GpuTimer timer(context, 1);
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    vkCmdFillBuffer(cmd, stats_buffer.get(), 0, VK_WHOLE_SIZE, 0);
    compute_barrier(cmd);
    timer.reset(cmd);
    record(cmd, ray_buffer, hit_buffer, stats_buffer);
    timer.mark(cmd, "trace");
  });
  result.gpu_ms = timer.total_ms();
  result.hits = download<Hit>(context, hit_buffer, rays.size());
  result.stats = download<TraceStats>(context, stats_buffer, 1)[0];
  return result;
}

TraceResult TracePass::trace(const GpuAccel& accel, std::span<const Ray> rays, bool any_hit, TraceAccess access,
                             TraceKernel kernel) {
  return run_trace(context_, rays, [&](VkCommandBuffer cmd, const Buffer& r, const Buffer& h, const Buffer& st) {
    record(cmd, accel, r, h, st, uint32_t(rays.size()), any_hit, access, kernel);
  });
}

}  // namespace vkrt
