// A compute pipeline built from embedded SPIR-V, whose descriptor set is a
// list of storage buffers (binding i = buffer i) plus one push-constant block;
// optionally some bindings are storage images (in GENERAL layout) or
// acceleration structures (ray query).
#pragma once
#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/buffer.hpp"
#include "vk/context.hpp"
#include "vk/image.hpp"

namespace vkrt {

struct SpecializationConstant {
  uint32_t id;
  uint32_t value;
};

// One binding's resource, in binding order (ComputePipeline::bind).
struct Binding {
  const Buffer* buffer = nullptr;                     // STORAGE_BUFFER
  const Image2D* image = nullptr;                     // STORAGE_IMAGE
  VkAccelerationStructureKHR as = VK_NULL_HANDLE;     // ACCELERATION_STRUCTURE_KHR
  Binding(const Buffer* b) : buffer(b) {}
  Binding(const Image2D* i) : image(i) {}
  Binding(VkAccelerationStructureKHR a) : as(a) {}
};

class DescriptorSet {
 public:
  DescriptorSet() = default;
  DescriptorSet(VkDevice device, VkDescriptorPool pool, VkDescriptorSet set) : device_(device), pool_(pool), set_(set) {}
  ~DescriptorSet();
  DescriptorSet(DescriptorSet&& other) noexcept;
  DescriptorSet& operator=(DescriptorSet&& other) noexcept;
  DescriptorSet(const DescriptorSet&) = delete;
  DescriptorSet& operator=(const DescriptorSet&) = delete;
  VkDescriptorSet get() const { return set_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

class ComputePipeline {
 public:
  // Pipelines created so far in this process (tests: a pass reused, not remade).
  static uint64_t created();

  ComputePipeline(Context& context, std::span<const uint32_t> spirv, uint32_t storage_buffers,
                  uint32_t push_constant_bytes, std::span<const SpecializationConstant> constants = {});
  // Binding i has type bindings[i]: VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
  // STORAGE_IMAGE or ACCELERATION_STRUCTURE_KHR.
  ComputePipeline(Context& context, std::span<const uint32_t> spirv, std::vector<VkDescriptorType> bindings,
                  uint32_t push_constant_bytes, std::span<const SpecializationConstant> constants = {});
  ~ComputePipeline();
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;

  // A descriptor set with buffers[i] at binding i (whole buffer).
  DescriptorSet bind(std::initializer_list<const Buffer*> buffers);
  DescriptorSet bind(std::span<const Buffer* const> buffers);
  // The same for typed bindings: the buffers fill the storage-buffer bindings
  // in order, `as` every acceleration-structure binding.
  DescriptorSet bind(std::initializer_list<const Buffer*> buffers, VkAccelerationStructureKHR as);
  DescriptorSet bind(std::span<const Buffer* const> buffers, VkAccelerationStructureKHR as);
  // Any binding types: bindings[i] at binding i, its kind matching the layout.
  DescriptorSet bind(std::span<const Binding> bindings);

  // Binds the pipeline and set, pushes constants, and dispatches enough
  // workgroups of `workgroup_size` for `invocations` (split over x and y when
  // x would exceed the device limit; shaders use linear_invocation_id()).
  void dispatch(VkCommandBuffer cmd, const DescriptorSet& set, const void* push, uint64_t invocations,
                uint32_t workgroup_size) const;
  // The same with an explicit workgroup count in x and y.
  void dispatch_groups(VkCommandBuffer cmd, const DescriptorSet& set, const void* push, uint32_t groups_x,
                       uint32_t groups_y = 1) const;

 private:
  Context& context_;
  std::vector<VkDescriptorType> types_;  // per binding
  uint32_t push_bytes_ = 0;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
};

// Splits a workgroup count over x and y within maxComputeWorkGroupCount[0].
void split_groups(uint64_t groups, uint32_t max_x, uint32_t& x, uint32_t& y);

}  // namespace vkrt
