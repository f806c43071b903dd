#include "vk/compute_pipeline.hpp"

#include <algorithm>
#include <atomic>
#include <string>
#include <utility>

#include "vk/vk_check.hpp"

namespace vkrt {

constexpr uint32_t DESCRIPTOR_SETS_PER_PIPELINE = 64;

DescriptorSet::~DescriptorSet() {
  if (set_ != VK_NULL_HANDLE && !device_work_abandoned()) vkFreeDescriptorSets(device_, pool_, 1, &set_);
}

DescriptorSet::DescriptorSet(DescriptorSet&& other) noexcept { *this = std::move(other); }

DescriptorSet& DescriptorSet::operator=(DescriptorSet&& other) noexcept {
  if (this != &other) {
    if (set_ != VK_NULL_HANDLE) vkFreeDescriptorSets(device_, pool_, 1, &set_);
    device_ = other.device_;
    pool_ = other.pool_;
    set_ = std::exchange(other.set_, VK_NULL_HANDLE);
  }
  return *this;
}

namespace {

std::vector<VkDescriptorType> storage_bindings(uint32_t count) {
  return std::vector<VkDescriptorType>(count, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
}

}  // namespace

ComputePipeline::ComputePipeline(Context& context, std::span<const uint32_t> spirv, uint32_t storage_buffers,
                                 uint32_t push_constant_bytes, std::span<const SpecializationConstant> constants)
    : ComputePipeline(context, spirv, storage_bindings(storage_buffers), push_constant_bytes, constants) {}

namespace {
std::atomic<uint64_t> pipelines_created{0};
}  // namespace

uint64_t ComputePipeline::created() { return pipelines_created.load(); }

ComputePipeline::ComputePipeline(Context& context, std::span<const uint32_t> spirv,
                                 std::vector<VkDescriptorType> types, uint32_t push_constant_bytes,
                                 std::span<const SpecializationConstant> constants)
    : context_(context), types_(std::move(types)), push_bytes_(push_constant_bytes) {
  pipelines_created.fetch_add(1);
  VkDevice device = context.device();
  const uint32_t count = uint32_t(types_.size());
  std::vector<VkDescriptorSetLayoutBinding> bindings(count);
  for (uint32_t i = 0; i < count; ++i) bindings[i] = {i, types_[i], 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = count;
  set_info.pBindings = bindings.data();
  VK_CHECK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout_));

  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_bytes};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout_;
  layout_info.pushConstantRangeCount = push_constant_bytes ? 1 : 0;
  layout_info.pPushConstantRanges = &range;
  VK_CHECK(vkCreatePipelineLayout(device, &layout_info, nullptr, &layout_));

  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = spirv.size_bytes();
  module_info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(device, &module_info, nullptr, &module));

  std::vector<VkSpecializationMapEntry> entries;
  std::vector<uint32_t> values;
  for (const auto& c : constants) {
    entries.push_back({c.id, uint32_t(values.size() * sizeof(uint32_t)), sizeof(uint32_t)});
    values.push_back(c.value);
  }
  VkSpecializationInfo spec{uint32_t(entries.size()), entries.data(), values.size() * sizeof(uint32_t),
                            values.data()};
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  info.stage.pSpecializationInfo = entries.empty() ? nullptr : &spec;
  info.layout = layout_;
  VkResult result = vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_);
  vkDestroyShaderModule(device, module, nullptr);
  VK_CHECK(result);

  std::vector<VkDescriptorPoolSize> pool_sizes;
  for (VkDescriptorType type : {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR}) {
    const uint32_t n = uint32_t(std::count(types_.begin(), types_.end(), type));
    if (n || type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER) pool_sizes.push_back({type, std::max(1u, n) * DESCRIPTOR_SETS_PER_PIPELINE});
  }
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pool_info.maxSets = DESCRIPTOR_SETS_PER_PIPELINE;
  pool_info.poolSizeCount = uint32_t(pool_sizes.size());
  pool_info.pPoolSizes = pool_sizes.data();
  VK_CHECK(vkCreateDescriptorPool(device, &pool_info, nullptr, &pool_));
}

ComputePipeline::~ComputePipeline() {
  if (device_work_abandoned()) return;  // a fence timed out: the device may still use it
  VkDevice device = context_.device();
  vkDestroyDescriptorPool(device, pool_, nullptr);
  vkDestroyPipeline(device, pipeline_, nullptr);
  vkDestroyPipelineLayout(device, layout_, nullptr);
  vkDestroyDescriptorSetLayout(device, set_layout_, nullptr);
}

DescriptorSet ComputePipeline::bind(std::initializer_list<const Buffer*> buffers) {
  return bind(std::span<const Buffer* const>(buffers.begin(), buffers.size()), VK_NULL_HANDLE);
}

DescriptorSet ComputePipeline::bind(std::span<const Buffer* const> buffers) { return bind(buffers, VK_NULL_HANDLE); }

DescriptorSet ComputePipeline::bind(std::initializer_list<const Buffer*> buffers, VkAccelerationStructureKHR as) {
  return bind(std::span<const Buffer* const>(buffers.begin(), buffers.size()), as);
}

DescriptorSet ComputePipeline::bind(std::span<const Buffer* const> buffers, VkAccelerationStructureKHR as) {
  const size_t buffer_bindings = size_t(std::count(types_.begin(), types_.end(), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER));
  CHECK_MSG(buffers.size() == buffer_bindings, "descriptor set needs one buffer per binding");
  CHECK_MSG(as != VK_NULL_HANDLE || buffer_bindings == types_.size(), "descriptor set needs an acceleration structure");
  std::vector<Binding> bindings;
  size_t next_buffer = 0;
  for (VkDescriptorType type : types_) {
    if (type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER) bindings.emplace_back(buffers[next_buffer++]);
    else bindings.emplace_back(as);
  }
  return bind(std::span<const Binding>(bindings));
}

DescriptorSet ComputePipeline::bind(std::span<const Binding> bindings) {
  CHECK_MSG(bindings.size() == types_.size(), "descriptor set needs one resource per binding");
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool_;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &set_layout_;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateDescriptorSets(context_.device(), &alloc, &set));
  DescriptorSet owned(context_.device(), pool_, set);

  // Reserved up front: the writes point into these vectors.
  std::vector<VkDescriptorBufferInfo> buffer_infos;
  std::vector<VkDescriptorImageInfo> image_infos;
  std::vector<VkWriteDescriptorSetAccelerationStructureKHR> as_writes;
  buffer_infos.reserve(types_.size());
  image_infos.reserve(types_.size());
  as_writes.reserve(types_.size());
  std::vector<VkWriteDescriptorSet> writes;
  for (uint32_t i = 0; i < types_.size(); ++i) {
    const Binding& b = bindings[i];
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.dstBinding = i;
    w.descriptorCount = 1;
    w.descriptorType = types_[i];
    switch (types_[i]) {
      case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER:
        CHECK_MSG(b.buffer != nullptr, "binding " + std::to_string(i) + " needs a buffer");
        if (b.buffer->size() > context_.info().max_storage_buffer_range)  // reachable by address only
          throw Error("binding " + std::to_string(i) + ": a buffer of " + std::to_string(b.buffer->size()) +
                      " bytes exceeds the device's maxStorageBufferRange of " +
                      std::to_string(context_.info().max_storage_buffer_range) +
                      " (this pass reads it through a binding; the scene is too large for it)");
        buffer_infos.push_back({b.buffer->get(), 0, VK_WHOLE_SIZE});
        w.pBufferInfo = &buffer_infos.back();
        break;
      case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
        CHECK_MSG(b.image != nullptr, "binding " + std::to_string(i) + " needs an image");
        image_infos.push_back({VK_NULL_HANDLE, b.image->storage_view(), VK_IMAGE_LAYOUT_GENERAL});
        w.pImageInfo = &image_infos.back();
        break;
      default:
        CHECK_MSG(b.as != VK_NULL_HANDLE, "binding " + std::to_string(i) + " needs an acceleration structure");
        as_writes.push_back({VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET_ACCELERATION_STRUCTURE_KHR});
        as_writes.back().accelerationStructureCount = 1;
        as_writes.back().pAccelerationStructures = &b.as;
        w.pNext = &as_writes.back();
    }
    writes.push_back(w);
  }
  vkUpdateDescriptorSets(context_.device(), uint32_t(writes.size()), writes.data(), 0, nullptr);
  return owned;
}

void split_groups(uint64_t groups, uint32_t max_x, uint32_t& x, uint32_t& y) {
  if (groups <= max_x) {
    x = uint32_t(groups);
    y = 1;
    return;
  }
  y = uint32_t((groups + max_x - 1) / max_x);
  x = uint32_t((groups + y - 1) / y);
}

void ComputePipeline::dispatch_groups(VkCommandBuffer cmd, const DescriptorSet& set, const void* push,
                                      uint32_t groups_x, uint32_t groups_y) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  VkDescriptorSet s = set.get();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &s, 0, nullptr);
  if (push_bytes_) vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes_, push);
  if (groups_x && groups_y) vkCmdDispatch(cmd, groups_x, groups_y, 1);
}

void ComputePipeline::dispatch(VkCommandBuffer cmd, const DescriptorSet& set, const void* push,
                               uint64_t invocations, uint32_t workgroup_size) const {
  uint32_t x = 0, y = 0;
  split_groups((invocations + workgroup_size - 1) / workgroup_size, context_.info().max_workgroup_count_x, x, y);
  dispatch_groups(cmd, set, push, x, y);
}

}  // namespace vkrt
