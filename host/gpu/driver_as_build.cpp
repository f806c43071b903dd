#include "gpu/driver_as_build.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

#include "check.hpp"
#include "trace_push.h"
#include "vk/compute_pipeline.hpp"
#include "vk/buffer.hpp"
#include "vk/gpu_timer.hpp"
#include "util/summary.hpp"
#include "vk/unique_handle.hpp"
#include "vk/vk_check.hpp"

namespace vkrt {
namespace {

// The KHR entry points, loaded from the device.
struct AsFunctions {
  PFN_vkGetAccelerationStructureBuildSizesKHR get_build_sizes = nullptr;
  PFN_vkCreateAccelerationStructureKHR create = nullptr;
  PFN_vkDestroyAccelerationStructureKHR destroy = nullptr;
  PFN_vkCmdBuildAccelerationStructuresKHR cmd_build = nullptr;
  PFN_vkGetAccelerationStructureDeviceAddressKHR as_address = nullptr;

  explicit AsFunctions(VkDevice device) {
    get_build_sizes = load<PFN_vkGetAccelerationStructureBuildSizesKHR>(device, "vkGetAccelerationStructureBuildSizesKHR");
    create = load<PFN_vkCreateAccelerationStructureKHR>(device, "vkCreateAccelerationStructureKHR");
    destroy = load<PFN_vkDestroyAccelerationStructureKHR>(device, "vkDestroyAccelerationStructureKHR");
    cmd_build = load<PFN_vkCmdBuildAccelerationStructuresKHR>(device, "vkCmdBuildAccelerationStructuresKHR");
    as_address = load<PFN_vkGetAccelerationStructureDeviceAddressKHR>(device, "vkGetAccelerationStructureDeviceAddressKHR");
  }

  template <typename Fn>
  static Fn load(VkDevice device, const char* name) {
    auto fn = reinterpret_cast<Fn>(vkGetDeviceProcAddr(device, name));
    if (!fn) throw Error(std::string("vkGetDeviceProcAddr returned no ") + name);
    return fn;
  }
};

uint64_t align_up(uint64_t value, uint64_t alignment) {
  return alignment <= 1 ? value : (value + alignment - 1) / alignment * alignment;
}

// Orders a previous build's writes (and the vertex upload) before the next build.
void build_barrier(VkCommandBuffer cmd, VkPipelineStageFlags src_stage, VkAccessFlags src_access) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = src_access;
  barrier.dstAccessMask = VK_ACCESS_ACCELERATION_STRUCTURE_READ_BIT_KHR |
                          VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR | VK_ACCESS_SHADER_READ_BIT;
  vkCmdPipelineBarrier(cmd, src_stage, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR, 0, 1, &barrier, 0,
                       nullptr, 0, nullptr);
}


// A device-local buffer reached by device address, holding a copy of
// `bytes` from the host, visible to acceleration-structure builds.
Buffer upload_addressed(Context& context, const void* data, VkDeviceSize bytes, VkBufferUsageFlags usage) {
  Buffer buffer(context, bytes, usage | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                MemoryKind::DeviceLocal);
  upload_bytes(context, buffer, data, bytes);
  context.submit_and_wait(
      [&](VkCommandBuffer cmd) { build_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT); });
  return buffer;
}

// A device-local buffer reached by device address (structure storage, scratch).
Buffer addressed_buffer(Context& context, VkDeviceSize bytes, VkBufferUsageFlags usage) {
  return Buffer(context, bytes, usage | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT, MemoryKind::DeviceLocal);
}

// One acceleration structure (BLAS or TLAS): storage, handle, scratch and
// the build info that refers to them.
struct Structure {
  Buffer storage, scratch;
  UniqueHandle<VkAccelerationStructureKHR> handle;
  VkAccelerationStructureGeometryKHR geometry{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_KHR};
  VkAccelerationStructureBuildGeometryInfoKHR build{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_GEOMETRY_INFO_KHR};
  VkAccelerationStructureBuildRangeInfoKHR range{};
  VkAccelerationStructureBuildSizesInfoKHR sizes{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_SIZES_INFO_KHR};

  // Sizes, storage, handle and scratch for `geometry` with `count` primitives.
  void create(Context& context, const AsFunctions& fn, VkAccelerationStructureTypeKHR type,
              VkBuildAccelerationStructureFlagsKHR flags, uint32_t count, uint64_t scratch_alignment) {
    VkDevice device = context.device();
    build.type = type;
    build.flags = flags;
    build.mode = VK_BUILD_ACCELERATION_STRUCTURE_MODE_BUILD_KHR;
    build.geometryCount = 1;
    build.pGeometries = &geometry;
    fn.get_build_sizes(device, VK_ACCELERATION_STRUCTURE_BUILD_TYPE_DEVICE_KHR, &build, &count, &sizes);
    storage = addressed_buffer(context, sizes.accelerationStructureSize,
                               VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_STORAGE_BIT_KHR);
    VkAccelerationStructureCreateInfoKHR create{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_CREATE_INFO_KHR};
    create.buffer = storage.get();
    create.size = sizes.accelerationStructureSize;
    create.type = type;
    VkAccelerationStructureKHR h = VK_NULL_HANDLE;
    VK_CHECK(fn.create(device, &create, nullptr, &h));
    handle = UniqueHandle<VkAccelerationStructureKHR>(
        h, [device, destroy = fn.destroy](VkAccelerationStructureKHR x) {
          if (!device_work_abandoned()) destroy(device, x, nullptr);
        });
    scratch = addressed_buffer(context, sizes.buildScratchSize + scratch_alignment, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    build.dstAccelerationStructure = handle.get();
    build.scratchData.deviceAddress = align_up(scratch.device_address(), scratch_alignment);
    range.primitiveCount = count;
  }

  void record(VkCommandBuffer cmd, const AsFunctions& fn) {
    build.pGeometries = &geometry;
    const VkAccelerationStructureBuildRangeInfoKHR* ranges = &range;
    fn.cmd_build(cmd, 1, &build, &ranges);
  }
};

VkPhysicalDeviceAccelerationStructurePropertiesKHR as_properties(Context& context) {
  VkPhysicalDeviceAccelerationStructurePropertiesKHR as_props{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_PROPERTIES_KHR};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &as_props;
  vkGetPhysicalDeviceProperties2(context.physical_device(), &props);
  return as_props;
}

}  // namespace

std::optional<std::string> driver_as_unavailable(Context& context, size_t triangles) {
  if (!context.ray_query_enabled()) {
    const DeviceInfo& d = context.info();
    std::string why = "ray query / acceleration structures not enabled on " + d.name + " (" + d.driver_name +
                      " " + d.driver_info + "): ";
    why += d.ray_query ? "create the Context with ContextOptions::ray_query"
                       : "the device lacks VK_KHR_acceleration_structure + VK_KHR_ray_query (older Mesa?)";
    return why;
  }
  if (triangles == 0) return "no triangles to build";
  const VkPhysicalDeviceAccelerationStructurePropertiesKHR as_props = as_properties(context);
  if (triangles > as_props.maxPrimitiveCount)
    return "the scene has " + std::to_string(triangles) + " triangles, more than the device's " +
           "maxPrimitiveCount of " + std::to_string(as_props.maxPrimitiveCount);
  return std::nullopt;
}

struct DriverAccelerationStructure::State {
  Context& context;
  AsFunctions fn;
  uint64_t scratch_alignment = 1;
  Buffer vertices, instances;
  Structure blas, tlas;
  bool blas_built = false, tlas_built = false;
  std::unique_ptr<ComputePipeline> pipeline;
  State(Context& c) : context(c), fn(c.device()) {}
};

DriverAccelerationStructure::DriverAccelerationStructure(Context& context, std::span<const glm::vec3> positions,
                                                         bool prefer_fast_trace) {
  CHECK_MSG(positions.size() % 3 == 0, "DriverAccelerationStructure: positions must hold 3 per triangle");
  if (auto why = driver_as_unavailable(context, positions.size() / 3)) throw Error(*why);
  s_ = std::make_unique<State>(context);
  State& s = *s_;
  const VkPhysicalDeviceAccelerationStructurePropertiesKHR as_props = as_properties(context);
  s.scratch_alignment = std::max<uint64_t>(as_props.minAccelerationStructureScratchOffsetAlignment, 1);

  // ---- the vertices, device local, uploaded through a staging buffer ----
  s.vertices = upload_addressed(context, positions.data(), positions.size_bytes(),
                                VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_BUILD_INPUT_READ_ONLY_BIT_KHR);
  s.blas.geometry.geometryType = VK_GEOMETRY_TYPE_TRIANGLES_KHR;
  s.blas.geometry.flags = VK_GEOMETRY_OPAQUE_BIT_KHR;
  auto& tri = s.blas.geometry.geometry.triangles;
  tri.sType = VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_TRIANGLES_DATA_KHR;
  tri.vertexFormat = VK_FORMAT_R32G32B32_SFLOAT;
  tri.vertexData.deviceAddress = s.vertices.device_address();
  tri.vertexStride = sizeof(glm::vec3);
  tri.maxVertex = uint32_t(positions.size() - 1);
  tri.indexType = VK_INDEX_TYPE_NONE_KHR;
  s.blas.create(context, s.fn, VK_ACCELERATION_STRUCTURE_TYPE_BOTTOM_LEVEL_KHR,
                prefer_fast_trace ? VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_TRACE_BIT_KHR
                                  : VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_BUILD_BIT_KHR,
                uint32_t(positions.size() / 3), s.scratch_alignment);
}

DriverAccelerationStructure::~DriverAccelerationStructure() = default;

DriverAsTiming DriverAccelerationStructure::time_builds(int reps) {
  State& s = *s_;
  reps = std::max(reps, 1);
  GpuTimer timer(s.context, 1);
  std::vector<double> gpu, host;
  for (int rep = 0; rep <= reps; ++rep) {  // rep 0 is the warm-up
    auto start = std::chrono::steady_clock::now();
    s.context.submit_and_wait([&](VkCommandBuffer cmd) {
      // The previous build's writes to the structure and scratch come first.
      build_barrier(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                    VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR);
      timer.reset(cmd);
      s.blas.record(cmd, s.fn);
      timer.mark(cmd, "build");
    });
    double host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (rep == 0) continue;
    host.push_back(host_ms);
    if (timer.available()) gpu.push_back(timer.total_ms());
  }
  s.blas_built = true;
  s.tlas_built = false;  // a rebuilt BLAS needs the TLAS rebuilt
  DriverAsTiming out;
  Summary g = summarize(gpu);  // zero without timestamps
  out.gpu_ms = g.median;
  out.gpu_ms_min = g.min;
  out.gpu_ms_max = g.max;
  out.host_ms = summarize(host).median;
  out.as_bytes = s.blas.sizes.accelerationStructureSize;
  out.scratch_bytes = s.blas.sizes.buildScratchSize;
  return out;
}

TraceResult DriverAccelerationStructure::trace(std::span<const Ray> rays, bool any_hit) {
  State& s = *s_;
  Context& context = s.context;
  if (!s.blas_built) time_builds(1);
  if (!s.tlas_built) {  // one instance of the BLAS, identity transform
    VkAccelerationStructureDeviceAddressInfoKHR address{
        VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_DEVICE_ADDRESS_INFO_KHR};
    address.accelerationStructure = s.blas.handle.get();
    VkAccelerationStructureInstanceKHR instance{};
    instance.transform.matrix[0][0] = instance.transform.matrix[1][1] = instance.transform.matrix[2][2] = 1.0f;
    instance.mask = 0xFF;
    instance.flags = VK_GEOMETRY_INSTANCE_TRIANGLE_FACING_CULL_DISABLE_BIT_KHR;
    instance.accelerationStructureReference = s.fn.as_address(context.device(), &address);
    s.instances = upload_addressed(context, &instance, sizeof(instance),
                                   VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_BUILD_INPUT_READ_ONLY_BIT_KHR);
    s.tlas.geometry.geometryType = VK_GEOMETRY_TYPE_INSTANCES_KHR;
    s.tlas.geometry.flags = VK_GEOMETRY_OPAQUE_BIT_KHR;
    s.tlas.geometry.geometry.instances.sType = VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_INSTANCES_DATA_KHR;
    s.tlas.geometry.geometry.instances.arrayOfPointers = VK_FALSE;
    s.tlas.geometry.geometry.instances.data.deviceAddress = s.instances.device_address();
    s.tlas.create(context, s.fn, VK_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL_KHR,
                  VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_TRACE_BIT_KHR, 1, s.scratch_alignment);
    context.submit_and_wait([&](VkCommandBuffer cmd) {
      build_barrier(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                    VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR);
      s.tlas.record(cmd, s.fn);
    });
    s.tlas_built = true;
  }
  if (!s.pipeline)
    s.pipeline = std::make_unique<ComputePipeline>(
        context, Kernel::trace_ray_query,
        std::vector<VkDescriptorType>{VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                      VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
        uint32_t(sizeof(gpu::TracePush)));

  TraceResult result;
  Buffer ray_buffer = make_storage_buffer(context, rays);
  Buffer hit_buffer(context, rays.size() * sizeof(Hit), STORAGE_USAGE, MemoryKind::DeviceLocal);
  DescriptorSet set = s.pipeline->bind({&ray_buffer, &hit_buffer}, s.tlas.handle.get());
  GpuTimer timer(context, 1);
  gpu::TracePush push{uint32_t(rays.size()), 0u, any_hit ? gpu::TRACE_FLAG_ANY_HIT : 0u, 0u};
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR;
    barrier.dstAccessMask = VK_ACCESS_ACCELERATION_STRUCTURE_READ_BIT_KHR;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
    timer.reset(cmd);
    s.pipeline->dispatch(cmd, set, &push, rays.size(), gpu::TRACE_WORKGROUP_SIZE);
    timer.mark(cmd, "trace");
  });
  result.gpu_ms = timer.total_ms();
  result.hits = download<Hit>(context, hit_buffer, rays.size());
  return result;
}

std::optional<DriverAsTiming> time_driver_as_build(Context& context, std::span<const glm::vec3> positions,
                                                   bool prefer_fast_trace, int reps, std::string* why_unavailable) {
  CHECK_MSG(positions.size() % 3 == 0, "time_driver_as_build: positions must hold 3 per triangle");
  if (auto why = driver_as_unavailable(context, positions.size() / 3)) {
    if (why_unavailable) *why_unavailable = *why;
    return std::nullopt;
  }
  return DriverAccelerationStructure(context, positions, prefer_fast_trace).time_builds(reps);
}

}  // namespace vkrt
