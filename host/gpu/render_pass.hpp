// The render pass (shaders/render*.comp): supersampled shading with hard
// shadows and optional ambient occlusion, in bounded dispatches (pixel
// tiles x sample ranges), accumulated per pixel with the reconstruction
// filter into a RenderTarget that stays on the device. The pass is
// recordable: bind() once per scene and target, then record_params() and
// record() into any command buffer (the viewer's frames); render() is the
// headless loop over the same calls (vkrt render, the tests).
#pragma once
#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "display_push.h"
#include "gpu/display_pass.hpp"
#include "gpu/gpu_bvh.hpp"
#include "gpu/intersect_tests.hpp"
#include "gpu/render_target.hpp"
#include "image/image.hpp"
#include "render/shading_data.hpp"
#include "ray.h"
#include "render_push.h"
#include "shading.h"
#include "scene/scene.hpp"
#include "vk/compute_pipeline.hpp"

namespace vkrt {

// What shading reads besides the BVH, on the device
// (render/shading_data.hpp makes it): every binding exists, buffers a scene
// does not need are placeholders, and `features` is the pipeline's
// specialization.
struct GpuShading {
  uint32_t features = 0;  // RENDER_FEATURE_*
  Buffer material_ids;    // per primitive (scene order)
  Buffer materials;       // GpuMaterial[]
  Buffer normals;         // vec4 x 3 per primitive
  Buffer tangents;        // vec4 x 3 per primitive
  Buffer texcoords;       // vec4 (uv0, uv1) x 3 per primitive
  Buffer colors;          // vec4 x 3 per primitive
  Buffer textures;        // GpuTexture[]
  Buffer texels;          // packed RGBA8, every texture's mip levels
  Buffer lights;          // GpuLight[]
  Buffer emitters;        // GpuTriangle[] of the emissive triangles, primitive id in v0.w
  Buffer emitter_table;   // LightAliasEntry[]
  Buffer env_texels;      // vec4[]
  Buffer env_marginal;    // float[]
  Buffer env_conditional; // float[]
  LightingInfo lighting;  // what make_render_params needs to know of the lights
  bool has(uint32_t feature) const { return (features & feature) != 0; }
};
// `settings`: the integrator and the lighting options (render_settings.hpp).
GpuShading upload_shading(Context& context, const Scene& scene, const RenderSettings& settings = {});
GpuShading upload_shading(Context& context, const Scene& scene, const ShadingData& data);

// How a render is split into dispatches so that each traces at most the
// budget's rays: tiles of `tile_pixels` consecutive pixels (row-major; the
// last tile may be shorter), `samples_per_pass` samples of every pixel of the
// tile per dispatch (at most MAX_SAMPLES_PER_PASS, so that no invocation runs
// long even for a tiny image).
struct RenderPlan {
  uint32_t tile_pixels = 0;
  uint32_t samples_per_pass = 0;
  uint64_t dispatches = 0;
};
inline constexpr uint32_t MAX_SAMPLES_PER_PASS = 64;
inline constexpr uint32_t MAX_TILE_PIXELS = 1u << 20;
RenderPlan plan_render(const gpu::RenderParams& params, uint64_t dispatch_ray_budget);
// At most: the camera ray, a shadow ray and the AO rays (the camera ray
// only in the inspection view modes).
uint64_t rays_per_sample(const gpu::RenderParams& params);
// Throws vkrt::Error naming the parameter that is out of range.
void check_render_params(const gpu::RenderParams& params);

struct RenderProgress {
  uint64_t samples_done = 0;   // camera samples (pixels x spp) so far
  uint64_t samples_total = 0;
  double elapsed_ms = 0;       // wall time since the render started
  double gpu_ms = 0;           // the dispatches' timestamps so far (Mrays/s is rays / GPU time everywhere)
  uint64_t rays_done = 0;      // rays of every kind traced so far, as counted by the shader
};

struct RenderOutput {
  Image image;                       // linear colour, alpha 1
  std::vector<gpu::AovPixel> aov;    // per pixel when params.write_aov
  std::vector<uint32_t> display;     // RGBA8 of the display pass, when render() was given one
  gpu::RenderStats stats{};
  double gpu_ms = 0;                 // sum of the dispatches' timestamps
  uint64_t dispatches = 0;
  // Camera samples taken (pixels x samples), and the fewest and most of any
  // pixel: spp and spp unless the render was stopped (`interrupted`).
  uint64_t samples_done = 0;
  uint32_t spp_min = 0, spp_max = 0;
  bool interrupted = false;
  uint64_t primary_rays() const;
  uint64_t shadow_rays() const;
  uint64_t ao_rays() const;
  uint64_t bounce_rays() const;  // continuation rays after the camera ray
  uint64_t rays() const { return primary_rays() + shadow_rays() + ao_rays() + bounce_rays(); }
  uint64_t nodes_visited() const;
  uint64_t tris_tested() const;
};

// What one render reads and writes, bound for the render pass: the
// descriptor set over the BVH, the shading data and the target, and the
// parameter buffer. Valid while they live.
class RenderBinding {
 public:
  const RenderTarget& target() const { return *target_; }

 private:
  friend class RenderPass;
  uint32_t features_ = 0;
  BvhLayout layout_ = BvhLayout::Bvh2;
  StructureKind structure_ = StructureKind::Bvh;  // another structure in the BVH's place
  gpu::StructurePush structure_params_{};
  bool addresses_ = false;  // the pipeline reads nodes and triangles through device addresses
  glm::uvec2 nodes_address_{0}, triangles_address_{0};
  uint32_t integrator_ = gpu::INTEGRATOR_DIRECT;  // of the last record_params
  uint32_t view_mode_ = gpu::VIEW_SHADED;  // of the last record_params
  DescriptorSet set_;
  Buffer params_;
  const RenderTarget* target_ = nullptr;
};

class RenderPass {
 public:
  // Pipelines are created for the variant the shading needs, on first use.
  // `tests`: the ray/triangle and ray/box tests of its traversals.
  explicit RenderPass(Context& context, IntersectTests tests = {});
  ~RenderPass();

  RenderBinding bind(const GpuBvh& bvh, const GpuShading& shading, const RenderTarget& target);
  // Records writing `params` into the binding's parameter buffer, between
  // barriers (earlier dispatches finish reading the old parameters first).
  // Checks them first (check_render_params) and that the image fits the
  // target (a smaller one renders into its top-left corner: the viewer's preview).
  void record_params(VkCommandBuffer cmd, RenderBinding& binding, const gpu::RenderParams& params);
  // Records one dispatch: samples [push.sample_begin, + sample_count) of the
  // pixels [push.tile_first, + tile_pixels), after a barrier on the
  // previous dispatch's sums. The pixels' sums restart at sample_begin 0.
  void record(VkCommandBuffer cmd, const RenderBinding& binding, const gpu::RenderPush& push);

  // The headless render: params.spp samples of every pixel into a new
  // target, one submission per dispatch of the plan; `progress` (optional)
  // is called after every dispatch. With `display`, the display pass runs
  // at the end and its RGBA8 image is read back too (RenderOutput::display).
  // Throws vkrt::Error on invalid parameters.
  // The sample passes run over the whole image in turn (every tile gets
  // pass k before any gets pass k + 1), so a render stopped by `stop`
  // (checked after each dispatch: vkrt render's SIGINT/SIGTERM) is a whole
  // image whose pixels hold spp_min or spp_max samples, each the weighted
  // mean of its own.
  RenderOutput render(const GpuBvh& bvh, const GpuShading& shading, const gpu::RenderParams& params,
                      uint64_t dispatch_ray_budget = uint64_t(1) << 21,
                      const std::function<void(const RenderProgress&)>& progress = {},
                      const gpu::DisplayPush* display = nullptr, const std::atomic<bool>* stop = nullptr);

 private:
  ComputePipeline& pipeline(uint32_t features, uint32_t integrator, bool track_depth, BvhLayout layout,
                            StructureKind structure, bool addresses);
  Context& context_;
  IntersectTests tests_;
  std::map<uint64_t, std::unique_ptr<ComputePipeline>> pipelines_;  // key: features, integrator, track_depth, layout, access
  std::unique_ptr<DisplayPass> display_;  // for render(), on first use
};

}  // namespace vkrt
