// Compute pipelines of the kernel table (kernel_table.hpp) and the
// descriptor-set layouts they read through. A DescriptorLayout is a list of
// typed bindings (binding i has type types[i]: storage buffers, storage
// images in GENERAL layout, or acceleration structures for ray query) and
// one push-constant block; its sets can be allocated before, and without,
// any pipeline. A ComputePipeline is one kernel over a layout: its own (the
// single-kernel passes), or a layout a pass shares between its kernels
// (the trace and render passes: gpu/kernel_cache.hpp).
#pragma once
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "kernel_table.hpp"
#include "vk/buffer.hpp"
#include "vk/context.hpp"
#include "vk/image.hpp"

namespace vkrt {

struct SpecializationConstant {
  uint32_t id;
  uint32_t value;
  bool operator==(const SpecializationConstant&) const = default;
};

// One binding's resource, in binding order (DescriptorLayout::allocate).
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

class DescriptorLayout {
 public:
  // `name` names the Vulkan objects (validation messages) and its sets.
  DescriptorLayout(Context& context, std::vector<VkDescriptorType> types, uint32_t push_constant_bytes,
                   std::string name);
  ~DescriptorLayout();
  DescriptorLayout(const DescriptorLayout&) = delete;
  DescriptorLayout& operator=(const DescriptorLayout&) = delete;

  // A set with bindings[i] at binding i (a buffer whole), its kind matching
  // the layout's. Pools are added as sets are allocated. Main thread only.
  DescriptorSet allocate(std::span<const Binding> bindings);
  DescriptorSet allocate(std::initializer_list<Binding> bindings) {
    return allocate(std::span<const Binding>(bindings.begin(), bindings.size()));
  }

  Context& context() const { return context_; }
  VkDescriptorSetLayout set_layout() const { return set_layout_; }
  VkPipelineLayout pipeline_layout() const { return pipeline_layout_; }
  const std::vector<VkDescriptorType>& types() const { return types_; }
  uint32_t push_constant_bytes() const { return push_bytes_; }
  const std::string& name() const { return name_; }

 private:
  VkDescriptorPool add_pool();
  Context& context_;
  std::vector<VkDescriptorType> types_;
  uint32_t push_bytes_ = 0;
  std::string name_;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout pipeline_layout_ = VK_NULL_HANDLE;
  std::vector<VkDescriptorPool> pools_;
};

class ComputePipeline {
 public:
  // Pipelines created so far in this process (tests: a pass reused, not
  // remade), the kernel cache's warm-up copies on their own devices aside.
  static uint64_t created();
  // While set on a thread, the pipelines it creates are not counted (the warm-ups).
  static void count_on_this_thread(bool counted);

  // `kernel` over a layout of its own: `storage_buffers` storage buffers,
  // or bindings[i] of type bindings[i].
  ComputePipeline(Context& context, Kernel kernel, uint32_t storage_buffers, uint32_t push_constant_bytes,
                  std::span<const SpecializationConstant> constants = {});
  ComputePipeline(Context& context, Kernel kernel, std::vector<VkDescriptorType> bindings,
                  uint32_t push_constant_bytes, std::span<const SpecializationConstant> constants = {});
  // `kernel` over a layout that outlives it (shared by a pass's kernels).
  // Thread-safe (a background compile: gpu/kernel_cache.hpp).
  ComputePipeline(DescriptorLayout& layout, Kernel kernel, std::span<const SpecializationConstant> constants = {});
  ~ComputePipeline();
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;

  Kernel kernel() const { return kernel_; }
  const DescriptorLayout& layout() const { return *layout_; }
  const std::vector<SpecializationConstant>& constants() const { return constants_; }
  double create_ms() const { return create_ms_; }  // vkCreateComputePipelines' wall time

  // A set of the pipeline's layout: buffers[i] at binding i (whole buffer);
  // with `as`, every acceleration-structure binding gets it.
  DescriptorSet bind(std::initializer_list<const Buffer*> buffers);
  DescriptorSet bind(std::span<const Buffer* const> buffers);
  DescriptorSet bind(std::initializer_list<const Buffer*> buffers, VkAccelerationStructureKHR as);
  DescriptorSet bind(std::span<const Buffer* const> buffers, VkAccelerationStructureKHR as);
  DescriptorSet bind(std::span<const Binding> bindings);

  // Binds the pipeline and set, pushes constants, and dispatches enough
  // workgroups of `workgroup_size` for `invocations` (split over x and y when
  // x would exceed the device limit; shaders use linear_invocation_id()).
  void dispatch(VkCommandBuffer cmd, const DescriptorSet& set, const void* push, uint64_t invocations,
                uint32_t workgroup_size) const;
  // The same with an explicit workgroup count in x and y.
  void dispatch_groups(VkCommandBuffer cmd, const DescriptorSet& set, const void* push, uint32_t groups_x,
                       uint32_t groups_y = 1) const;
  // The same with the workgroup counts read by the device from `args` at
  // `offset` (a VkDispatchIndirectCommand; the buffer needs INDIRECT usage).
  void dispatch_indirect(VkCommandBuffer cmd, const DescriptorSet& set, const void* push, const Buffer& args,
                         VkDeviceSize offset) const;

 private:
  void create(std::span<const SpecializationConstant> constants);
  void record_bind(VkCommandBuffer cmd, const DescriptorSet& set, const void* push) const;
  Context& context_;
  Kernel kernel_;
  std::vector<SpecializationConstant> constants_;
  std::unique_ptr<DescriptorLayout> own_layout_;  // the single-kernel constructors'
  DescriptorLayout* layout_ = nullptr;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  double create_ms_ = 0;
};

// Splits a workgroup count over x and y within maxComputeWorkGroupCount[0].
void split_groups(uint64_t groups, uint32_t max_x, uint32_t& x, uint32_t& y);

// A short name of a pipeline for logs: the kernel's name, and its
// specialization constants as id=value when it has any.
std::string pipeline_label(Kernel kernel, std::span<const SpecializationConstant> constants);

}  // namespace vkrt
