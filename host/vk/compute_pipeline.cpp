#include "vk/compute_pipeline.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <utility>

#include "vk/vk_check.hpp"

namespace vkrt {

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

constexpr uint32_t DESCRIPTOR_SETS_PER_POOL = 64;

std::vector<VkDescriptorType> storage_bindings(uint32_t count) {
  return std::vector<VkDescriptorType>(count, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
}

std::atomic<uint64_t> pipelines_created{0};
thread_local bool counted_on_thread = true;

}  // namespace

// --- DescriptorLayout ---------------------------------------------------------

DescriptorLayout::DescriptorLayout(Context& context, std::vector<VkDescriptorType> types, uint32_t push_constant_bytes,
                                   std::string name)
    : context_(context), types_(std::move(types)), push_bytes_(push_constant_bytes), name_(std::move(name)) {
  VkDevice device = context.device();
  const uint32_t count = uint32_t(types_.size());
  std::vector<VkDescriptorSetLayoutBinding> bindings(count);
  for (uint32_t i = 0; i < count; ++i) bindings[i] = {i, types_[i], 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = count;
  set_info.pBindings = bindings.data();
  VK_CHECK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout_));
  context.name_object(uint64_t(set_layout_), VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, name_ + " set layout");

  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_bytes};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout_;
  layout_info.pushConstantRangeCount = push_constant_bytes ? 1 : 0;
  layout_info.pPushConstantRanges = &range;
  VkResult result = vkCreatePipelineLayout(device, &layout_info, nullptr, &pipeline_layout_);
  if (result != VK_SUCCESS) vkDestroyDescriptorSetLayout(device, set_layout_, nullptr);
  VK_CHECK(result);
  context.name_object(uint64_t(pipeline_layout_), VK_OBJECT_TYPE_PIPELINE_LAYOUT, name_ + " pipeline layout");
}

DescriptorLayout::~DescriptorLayout() {
  if (device_work_abandoned()) return;  // a fence timed out: the device may still use them
  VkDevice device = context_.device();
  for (VkDescriptorPool pool : pools_) vkDestroyDescriptorPool(device, pool, nullptr);
  vkDestroyPipelineLayout(device, pipeline_layout_, nullptr);
  vkDestroyDescriptorSetLayout(device, set_layout_, nullptr);
}

VkDescriptorPool DescriptorLayout::add_pool() {
  std::vector<VkDescriptorPoolSize> pool_sizes;
  for (VkDescriptorType type : {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR}) {
    const uint32_t n = uint32_t(std::count(types_.begin(), types_.end(), type));
    if (n || type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)
      pool_sizes.push_back({type, std::max(1u, n) * DESCRIPTOR_SETS_PER_POOL});
  }
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pool_info.maxSets = DESCRIPTOR_SETS_PER_POOL;
  pool_info.poolSizeCount = uint32_t(pool_sizes.size());
  pool_info.pPoolSizes = pool_sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(context_.device(), &pool_info, nullptr, &pool));
  context_.name_object(uint64_t(pool), VK_OBJECT_TYPE_DESCRIPTOR_POOL,
                       name_ + " descriptor pool " + std::to_string(pools_.size()));
  pools_.push_back(pool);
  return pool;
}

DescriptorSet DescriptorLayout::allocate(std::span<const Binding> bindings) {
  CHECK_MSG(bindings.size() == types_.size(), name_ + ": a descriptor set needs one resource per binding (" +
                                                  std::to_string(types_.size()) + "), not " +
                                                  std::to_string(bindings.size()));
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &set_layout_;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkResult result = VK_ERROR_OUT_OF_POOL_MEMORY;
  // The newest pool first (the older ones are full or nearly); a new pool
  // when it has no room.
  for (size_t tries = 0; tries < 2 && result != VK_SUCCESS; ++tries) {
    alloc.descriptorPool = pools_.empty() || tries == 1 ? add_pool() : pools_.back();
    result = vkAllocateDescriptorSets(context_.device(), &alloc, &set);
    if (result != VK_ERROR_OUT_OF_POOL_MEMORY && result != VK_ERROR_FRAGMENTED_POOL) break;
  }
  VK_CHECK(result);
  DescriptorSet owned(context_.device(), alloc.descriptorPool, set);
  context_.name_object(uint64_t(set), VK_OBJECT_TYPE_DESCRIPTOR_SET, name_ + " set");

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
        CHECK_MSG(b.buffer != nullptr, name_ + ": binding " + std::to_string(i) + " needs a buffer");
        if (b.buffer->size() > context_.info().max_storage_buffer_range)  // reachable by address only
          throw Error(name_ + ": binding " + std::to_string(i) + ": a buffer of " + std::to_string(b.buffer->size()) +
                      " bytes exceeds the device's maxStorageBufferRange of " +
                      std::to_string(context_.info().max_storage_buffer_range) +
                      " (this pass reads it through a binding; the scene or image is too large for it)");
        buffer_infos.push_back({b.buffer->get(), 0, VK_WHOLE_SIZE});
        w.pBufferInfo = &buffer_infos.back();
        break;
      case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
        CHECK_MSG(b.image != nullptr, name_ + ": binding " + std::to_string(i) + " needs an image");
        image_infos.push_back({VK_NULL_HANDLE, b.image->storage_view(), VK_IMAGE_LAYOUT_GENERAL});
        w.pImageInfo = &image_infos.back();
        break;
      default:
        CHECK_MSG(b.as != VK_NULL_HANDLE,
                  name_ + ": binding " + std::to_string(i) + " needs an acceleration structure");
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

// --- ComputePipeline -----------------------------------------------------------

uint64_t ComputePipeline::created() { return pipelines_created.load(); }

void ComputePipeline::count_on_this_thread(bool counted) { counted_on_thread = counted; }

std::string pipeline_label(Kernel kernel, std::span<const SpecializationConstant> constants) {
  std::string label = kernel_info(kernel).name;
  for (size_t i = 0; i < constants.size(); ++i)
    label += (i == 0 ? " (" : ", ") + std::to_string(constants[i].id) + "=" + std::to_string(constants[i].value);
  return constants.empty() ? label : label + ")";
}

ComputePipeline::ComputePipeline(Context& context, Kernel kernel, uint32_t storage_buffers, uint32_t push_constant_bytes,
                                 std::span<const SpecializationConstant> constants)
    : ComputePipeline(context, kernel, storage_bindings(storage_buffers), push_constant_bytes, constants) {}

ComputePipeline::ComputePipeline(Context& context, Kernel kernel, std::vector<VkDescriptorType> types,
                                 uint32_t push_constant_bytes, std::span<const SpecializationConstant> constants)
    : context_(context), kernel_(kernel) {
  own_layout_ = std::make_unique<DescriptorLayout>(context, std::move(types), push_constant_bytes,
                                                   kernel_info(kernel).name);
  layout_ = own_layout_.get();
  create(constants);
}

ComputePipeline::ComputePipeline(DescriptorLayout& layout, Kernel kernel,
                                 std::span<const SpecializationConstant> constants)
    : context_(layout.context()), kernel_(kernel), layout_(&layout) {
  create(constants);
}

void ComputePipeline::create(std::span<const SpecializationConstant> constants) {
  if (counted_on_thread) pipelines_created.fetch_add(1);
  constants_.assign(constants.begin(), constants.end());
  VkDevice device = context_.device();
  const std::span<const uint32_t> spirv = kernel_info(kernel_).spirv;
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
  info.layout = layout_->pipeline_layout();
  auto start = std::chrono::steady_clock::now();
  VkResult result = vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_);
  create_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  vkDestroyShaderModule(device, module, nullptr);
  VK_CHECK(result);
  const std::string label = pipeline_label(kernel_, constants);
  context_.name_object(uint64_t(pipeline_), VK_OBJECT_TYPE_PIPELINE, label);
  // VKRT_PIPELINE_LOG=FILE: one line per pipeline created, its label and
  // vkCreateComputePipelines' time (drivers that compile at first
  // dispatch, lavapipe among them, spend their time there instead).
  if (const char* log = std::getenv("VKRT_PIPELINE_LOG")) {
    static std::mutex log_mutex;
    std::lock_guard<std::mutex> lock(log_mutex);
    if (FILE* f = std::fopen(log, "a")) {
      std::fprintf(f, "create %s %.1f ms\n", label.c_str(), create_ms_);
      std::fclose(f);
    }
  }
}

ComputePipeline::~ComputePipeline() {
  if (device_work_abandoned()) return;  // a fence timed out: the device may still use it
  vkDestroyPipeline(context_.device(), pipeline_, nullptr);
}

DescriptorSet ComputePipeline::bind(std::initializer_list<const Buffer*> buffers) {
  return bind(std::span<const Buffer* const>(buffers.begin(), buffers.size()), VK_NULL_HANDLE);
}

DescriptorSet ComputePipeline::bind(std::span<const Buffer* const> buffers) { return bind(buffers, VK_NULL_HANDLE); }

DescriptorSet ComputePipeline::bind(std::initializer_list<const Buffer*> buffers, VkAccelerationStructureKHR as) {
  return bind(std::span<const Buffer* const>(buffers.begin(), buffers.size()), as);
}

DescriptorSet ComputePipeline::bind(std::span<const Buffer* const> buffers, VkAccelerationStructureKHR as) {
  const std::vector<VkDescriptorType>& types = layout_->types();
  const size_t buffer_bindings = size_t(std::count(types.begin(), types.end(), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER));
  CHECK_MSG(buffers.size() == buffer_bindings, "descriptor set needs one buffer per binding");
  CHECK_MSG(as != VK_NULL_HANDLE || buffer_bindings == types.size(), "descriptor set needs an acceleration structure");
  std::vector<Binding> bindings;
  size_t next_buffer = 0;
  for (VkDescriptorType type : types) {
    if (type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER) bindings.emplace_back(buffers[next_buffer++]);
    else bindings.emplace_back(as);
  }
  return bind(std::span<const Binding>(bindings));
}

DescriptorSet ComputePipeline::bind(std::span<const Binding> bindings) {
  return layout_->allocate(bindings);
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

void ComputePipeline::record_bind(VkCommandBuffer cmd, const DescriptorSet& set, const void* push) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  VkDescriptorSet s = set.get();
  VkPipelineLayout layout = layout_->pipeline_layout();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &s, 0, nullptr);
  if (uint32_t bytes = layout_->push_constant_bytes())
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, bytes, push);
}

void ComputePipeline::dispatch_groups(VkCommandBuffer cmd, const DescriptorSet& set, const void* push,
                                      uint32_t groups_x, uint32_t groups_y) const {
  record_bind(cmd, set, push);
  if (groups_x && groups_y) vkCmdDispatch(cmd, groups_x, groups_y, 1);
}

void ComputePipeline::dispatch_indirect(VkCommandBuffer cmd, const DescriptorSet& set, const void* push,
                                        const Buffer& args, VkDeviceSize offset) const {
  record_bind(cmd, set, push);
  vkCmdDispatchIndirect(cmd, args.get(), offset);
}

void ComputePipeline::dispatch(VkCommandBuffer cmd, const DescriptorSet& set, const void* push,
                               uint64_t invocations, uint32_t workgroup_size) const {
  uint32_t x = 0, y = 0;
  split_groups((invocations + workgroup_size - 1) / workgroup_size, context_.info().max_workgroup_count_x, x, y);
  dispatch_groups(cmd, set, push, x, y);
}

}  // namespace vkrt
