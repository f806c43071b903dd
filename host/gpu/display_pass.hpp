// The display pass (shaders/display.comp): a render target's sums -> its
// 8-bit display image, by tone mapping (shaded view), plain sRGB encoding
// (colour views) or the colour scale (scalar views). Recorded into the
// caller's command buffer; `vkrt render` reads the result back as its PNG,
// the viewer blits it into the window.
#pragma once
#include <array>

#include "display_push.h"
#include "gpu/render_target.hpp"
#include "vk/compute_pipeline.hpp"

namespace vkrt {

class DisplayPass {
 public:
  explicit DisplayPass(Context& context);

  // A descriptor set for `target` (valid while the target lives).
  DescriptorSet bind(const RenderTarget& target);
  // Records the pass over the target's top-left `extent` (the whole target
  // when zero), then a barrier: compute and transfer work after it see the
  // display image.
  void record(VkCommandBuffer cmd, const RenderTarget& target, const DescriptorSet& set, const gpu::DisplayPush& push,
              VkExtent2D extent = {0, 0}) const;

 private:
  Context& context_;
  Buffer thresholds_;
  ComputePipeline pipeline_;
};

}  // namespace vkrt
