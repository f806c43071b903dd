#include "gpu/driver_as_build.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <utility>
#include <vector>

#include "check.hpp"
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
  PFN_vkGetBufferDeviceAddress buffer_address = nullptr;

  explicit AsFunctions(VkDevice device) {
    get_build_sizes = load<PFN_vkGetAccelerationStructureBuildSizesKHR>(device, "vkGetAccelerationStructureBuildSizesKHR");
    create = load<PFN_vkCreateAccelerationStructureKHR>(device, "vkCreateAccelerationStructureKHR");
    destroy = load<PFN_vkDestroyAccelerationStructureKHR>(device, "vkDestroyAccelerationStructureKHR");
    cmd_build = load<PFN_vkCmdBuildAccelerationStructuresKHR>(device, "vkCmdBuildAccelerationStructuresKHR");
    buffer_address = load<PFN_vkGetBufferDeviceAddress>(device, "vkGetBufferDeviceAddress");
  }

  template <typename Fn>
  static Fn load(VkDevice device, const char* name) {
    auto fn = reinterpret_cast<Fn>(vkGetDeviceProcAddr(device, name));
    if (!fn) throw Error(std::string("vkGetDeviceProcAddr returned no ") + name);
    return fn;
  }
};

// A buffer whose memory is allocated with VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT.
class AddressedBuffer {
 public:
  AddressedBuffer(Context& context, const AsFunctions& fn, VkDeviceSize bytes, VkBufferUsageFlags usage)
      : device_(context.device()) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = std::max<VkDeviceSize>(bytes, 16);
    info.usage = usage | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(device_, &info, nullptr, &buffer_));

    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(device_, buffer_, &req);
    VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.pNext = &flags;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = context.memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    VkResult result = vkAllocateMemory(device_, &alloc, nullptr, &memory_);
    if (result != VK_SUCCESS) {
      release();
      if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
        throw Error("out of memory allocating an acceleration-structure buffer of " + std::to_string(bytes) +
                    " bytes");
      VK_CHECK(result);
    }
    VK_CHECK(vkBindBufferMemory(device_, buffer_, memory_, 0));
    VkBufferDeviceAddressInfo address{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    address.buffer = buffer_;
    address_ = fn.buffer_address(device_, &address);
  }
  ~AddressedBuffer() { release(); }
  AddressedBuffer(const AddressedBuffer&) = delete;
  AddressedBuffer& operator=(const AddressedBuffer&) = delete;

  VkBuffer get() const { return buffer_; }
  VkDeviceAddress address() const { return address_; }

 private:
  void release() {
    if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
    if (memory_) vkFreeMemory(device_, memory_, nullptr);
    buffer_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
  }
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceAddress address_ = 0;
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

}  // namespace

std::optional<DriverAsTiming> time_driver_as_build(Context& context, std::span<const glm::vec3> positions,
                                                   bool prefer_fast_trace, int reps, std::string* why_unavailable) {
  auto unavailable = [&](std::string why) -> std::optional<DriverAsTiming> {
    if (why_unavailable) *why_unavailable = std::move(why);
    return std::nullopt;
  };
  if (!context.ray_query_enabled()) {
    const DeviceInfo& d = context.info();
    std::string why = "ray query / acceleration structures not enabled on " + d.name + " (" + d.driver_name +
                      " " + d.driver_info + "): ";
    why += d.ray_query ? "create the Context with ContextOptions::ray_query"
                       : "the device lacks VK_KHR_acceleration_structure + VK_KHR_ray_query (older Mesa?)";
    return unavailable(why);
  }
  CHECK_MSG(positions.size() % 3 == 0, "time_driver_as_build: positions must hold 3 per triangle");
  if (positions.empty()) return unavailable("no triangles to build");
  const uint32_t triangles = uint32_t(positions.size() / 3);
  reps = std::max(reps, 1);

  VkDevice device = context.device();
  AsFunctions fn(device);

  VkPhysicalDeviceAccelerationStructurePropertiesKHR as_props{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_PROPERTIES_KHR};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &as_props;
  vkGetPhysicalDeviceProperties2(context.physical_device(), &props);
  if (triangles > as_props.maxPrimitiveCount)
    return unavailable("the scene has " + std::to_string(triangles) + " triangles, more than the device's " +
                       "maxPrimitiveCount of " + std::to_string(as_props.maxPrimitiveCount));

  // ---- the vertices, device local, uploaded through a staging buffer ----
  const VkDeviceSize vertex_bytes = positions.size_bytes();
  AddressedBuffer vertices(context, fn, vertex_bytes,
                           VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_BUILD_INPUT_READ_ONLY_BIT_KHR |
                               VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  {
    Buffer staging(context, vertex_bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::HostVisible);
    std::memcpy(staging.mapped(), positions.data(), vertex_bytes);
    context.submit_and_wait([&](VkCommandBuffer cmd) {
      VkBufferCopy region{0, 0, vertex_bytes};
      vkCmdCopyBuffer(cmd, staging.get(), vertices.get(), 1, &region);
      build_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    });
  }

  // ---- geometry and sizes ----
  VkAccelerationStructureGeometryKHR geometry{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_KHR};
  geometry.geometryType = VK_GEOMETRY_TYPE_TRIANGLES_KHR;
  geometry.flags = VK_GEOMETRY_OPAQUE_BIT_KHR;
  auto& tri = geometry.geometry.triangles;
  tri.sType = VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_TRIANGLES_DATA_KHR;
  tri.vertexFormat = VK_FORMAT_R32G32B32_SFLOAT;
  tri.vertexData.deviceAddress = vertices.address();
  tri.vertexStride = sizeof(glm::vec3);
  tri.maxVertex = uint32_t(positions.size() - 1);
  tri.indexType = VK_INDEX_TYPE_NONE_KHR;

  VkAccelerationStructureBuildGeometryInfoKHR build{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_GEOMETRY_INFO_KHR};
  build.type = VK_ACCELERATION_STRUCTURE_TYPE_BOTTOM_LEVEL_KHR;
  build.flags = prefer_fast_trace ? VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_TRACE_BIT_KHR
                                  : VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_BUILD_BIT_KHR;
  build.mode = VK_BUILD_ACCELERATION_STRUCTURE_MODE_BUILD_KHR;
  build.geometryCount = 1;
  build.pGeometries = &geometry;

  VkAccelerationStructureBuildSizesInfoKHR sizes{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_SIZES_INFO_KHR};
  fn.get_build_sizes(device, VK_ACCELERATION_STRUCTURE_BUILD_TYPE_DEVICE_KHR, &build, &triangles, &sizes);

  // ---- the acceleration structure and the scratch buffer ----
  AddressedBuffer as_storage(context, fn, sizes.accelerationStructureSize,
                             VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_STORAGE_BIT_KHR);
  VkAccelerationStructureCreateInfoKHR create{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_CREATE_INFO_KHR};
  create.buffer = as_storage.get();
  create.offset = 0;
  create.size = sizes.accelerationStructureSize;
  create.type = VK_ACCELERATION_STRUCTURE_TYPE_BOTTOM_LEVEL_KHR;
  VkAccelerationStructureKHR as_handle = VK_NULL_HANDLE;
  VK_CHECK(fn.create(device, &create, nullptr, &as_handle));
  UniqueHandle<VkAccelerationStructureKHR> as(
      as_handle, [device, destroy = fn.destroy](VkAccelerationStructureKHR h) { destroy(device, h, nullptr); });

  const uint64_t scratch_alignment = std::max<uint64_t>(as_props.minAccelerationStructureScratchOffsetAlignment, 1);
  AddressedBuffer scratch(context, fn, sizes.buildScratchSize + scratch_alignment,
                          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  build.dstAccelerationStructure = as.get();
  build.scratchData.deviceAddress = align_up(scratch.address(), scratch_alignment);

  VkAccelerationStructureBuildRangeInfoKHR range{};
  range.primitiveCount = triangles;
  const VkAccelerationStructureBuildRangeInfoKHR* ranges = &range;

  // ---- warm-up, then the timed builds ----
  GpuTimer timer(context, 1);
  std::vector<double> gpu, host;
  for (int rep = 0; rep <= reps; ++rep) {
    auto start = std::chrono::steady_clock::now();
    context.submit_and_wait([&](VkCommandBuffer cmd) {
      // The previous build's writes to the structure and scratch come first.
      build_barrier(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                    VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR);
      timer.reset(cmd);
      fn.cmd_build(cmd, 1, &build, &ranges);
      timer.mark(cmd, "build");
    });
    double host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (rep == 0) continue;  // warm-up
    host.push_back(host_ms);
    if (timer.available()) gpu.push_back(timer.total_ms());
  }

  DriverAsTiming out;
  Summary g = summarize(gpu);  // zero without timestamps
  out.gpu_ms = g.median;
  out.gpu_ms_min = g.min;
  out.gpu_ms_max = g.max;
  out.host_ms = summarize(host).median;
  out.as_bytes = sizes.accelerationStructureSize;
  out.scratch_bytes = sizes.buildScratchSize;
  return out;
}

}  // namespace vkrt
