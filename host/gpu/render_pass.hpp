// The render pass (shaders/render.comp): one primary ray per pixel centre,
// Lambert shading with one directional light, linear colour and per-pixel hits.
#pragma once
#include <vector>

#include "gpu/gpu_bvh.hpp"
#include "image/image.hpp"
#include "ray.h"
#include "render_push.h"
#include "scene/scene.hpp"
#include "trace_push.h"
#include "vk/compute_pipeline.hpp"

namespace vkrt {

// What shading reads besides the BVH: a material id per primitive (scene
// order) and the materials.
struct GpuShading {
  Buffer material_ids;
  Buffer materials;
};
GpuShading upload_shading(Context& context, const Scene& scene);

struct RenderOutput {
  Image image;
  std::vector<gpu::Hit> hits;  // per pixel
  gpu::TraceStats stats{};
  double gpu_ms = 0;
};

class RenderPass {
 public:
  explicit RenderPass(Context& context);
  RenderOutput render(const GpuBvh& bvh, const GpuShading& shading, const gpu::RenderPush& push);

 private:
  Context& context_;
  ComputePipeline pipeline_;
};

}  // namespace vkrt
