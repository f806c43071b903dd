#include "gpu/display_pass.hpp"

#include "check.hpp"

namespace vkrt {

namespace {
std::vector<VkDescriptorType> display_bindings() {
  std::vector<VkDescriptorType> types(gpu::DISPLAY_BINDINGS, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
  types[gpu::DISPLAY_BINDING_THRESHOLDS] = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  return types;
}
}  // namespace

DisplayPass::DisplayPass(Context& context)
    : context_(context),
      thresholds_(make_storage_buffer(context, std::span<const float>(srgb8_thresholds()))),
      pipeline_(context, Kernel::display, display_bindings(), sizeof(gpu::DisplayPush)) {
  static_assert(gpu::SRGB8_THRESHOLDS == 255);
  context.name_object(uint64_t(thresholds_.get()), VK_OBJECT_TYPE_BUFFER, "sRGB8 thresholds");
}

DescriptorSet DisplayPass::bind(const RenderTarget& target) {
  Binding bindings[] = {&target.accum(), &target.display(), &thresholds_};
  return pipeline_.bind(std::span<const Binding>(bindings));
}

void DisplayPass::record(VkCommandBuffer cmd, const RenderTarget& target, const DescriptorSet& set,
                         const gpu::DisplayPush& push, VkExtent2D extent) const {
  if (extent.width == 0 || extent.height == 0) extent = {target.width(), target.height()};
  CHECK(extent.width <= target.width() && extent.height <= target.height());
  compute_barrier(cmd);  // the render's sums -> this pass; earlier reads of the display image -> its writes
  uint32_t g = gpu::DISPLAY_WORKGROUP_SIZE;
  pipeline_.dispatch_groups(cmd, set, &push, (extent.width + g - 1) / g, (extent.height + g - 1) / g);
  compute_barrier(cmd);
}

}  // namespace vkrt
