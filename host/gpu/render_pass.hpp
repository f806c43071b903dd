// The wavefront renderer (docs/architecture.md, "A frame"): supersampled
// shading by direct lighting or path tracing, the inspection views and the
// AOVs, as stages over queues in device memory (shaders/shared/wavefront.h):
// camera rays (wf_generate) -> closest hits (the trace kernel of the
// structure, trace_pass.hpp) -> shading without traversal (wf_shade) ->
// shadow rays, any hit (the same trace kernel) -> their verdicts
// (wf_resolve) -> the next bounce over the paths still alive, and at the
// end the film (wf_accumulate), which adds each pixel's samples to its sums
// in a RenderTarget in sample order. At most paths_in_flight() paths are in
// flight: a tile larger than that is rendered in several waves.
//
// The pass is recordable: bind() once per scene and target, then
// record_params() and record() into any command buffer (the viewer's
// frames); render() is the headless loop over the same calls (vkrt render,
// the tests). Its pipelines come from the Context's KernelCache:
// kernels() lists what a render will run, ready() asks for them without
// waiting (the viewer), prepare() compiles them in parallel and waits.
#pragma once
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "display_push.h"
#include "gpu/display_pass.hpp"
#include "gpu/gpu_accel.hpp"
#include "gpu/intersect_tests.hpp"
#include "gpu/kernel_cache.hpp"
#include "gpu/render_target.hpp"
#include "gpu/trace_pass.hpp"
#include "image/image.hpp"
#include "ray.h"
#include "render_push.h"
#include "wavefront.h"
#include "vk/compute_pipeline.hpp"
#include "vk/gpu_timer.hpp"

namespace vkrt {

// What shading reads besides the structure, on the device: every binding
// exists, buffers a scene does not need are placeholders, and `features`
// is the shading kernel's specialization (render/gpu_shading.hpp uploads a
// scene's).
struct ShadingBuffers {
  uint32_t features = 0;  // RENDER_FEATURE_*
  Buffer material_ids;    // per primitive (scene order; RENDER_FEATURE_INSTANCES: per attribute id)
  Buffer materials;       // GpuMaterial[]
  Buffer normals;         // vec4 x 3 per primitive
  Buffer tangents;        // vec4 x 3 per primitive
  Buffer texcoords;       // vec4 (uv0, uv1) x 3 per primitive
  Buffer colors;          // vec4 x 3 per primitive
  Buffer textures;        // GpuTexture[]
  Buffer texels;          // packed RGBA8, every texture's mip levels
  Buffer lights;          // GpuLight[]
  Buffer emitters;        // GpuTriangle[] of the emissive triangles, primitive id in v0.w (lighting_data.hpp)
  Buffer emitter_table;   // LightAliasEntry[]
  Buffer env_texels;      // vec4[]
  Buffer env_marginal;    // float[]
  Buffer env_conditional; // float[]
  bool has(uint32_t feature) const { return (features & feature) != 0; }
};

// How a headless render is split into record() calls: tiles of
// `tile_pixels` consecutive pixels (row-major; the last tile may be
// shorter), `samples_per_pass` samples of every pixel of the tile per call
// (at most MAX_SAMPLES_PER_PASS), at most the given number of camera
// samples (paths) per call.
struct RenderPlan {
  uint32_t tile_pixels = 0;
  uint32_t samples_per_pass = 0;
  uint64_t dispatches = 0;  // record() calls
};
inline constexpr uint32_t MAX_SAMPLES_PER_PASS = 64;
// The features a scene's shading keeps in the viewer's fast kernels, which
// it shows while the scene's own compile (no textures, normal maps or
// alpha test: the costly ones to compile; docs/viewer.md).
inline constexpr uint32_t FAST_FEATURES = ~(gpu::RENDER_FEATURE_TEXTURES | gpu::RENDER_FEATURE_NORMAL_MAPS |
                                            gpu::RENDER_FEATURE_ALPHA);
inline constexpr uint32_t MAX_TILE_PIXELS = 1u << 20;
RenderPlan plan_render(const gpu::RenderParams& params, uint64_t paths_per_call);
// At most: the camera ray, a shadow ray and the AO rays (the camera ray
// only in the inspection view modes) per bounce.
uint64_t rays_per_sample(const gpu::RenderParams& params);
// The most shadow rays one path adds at one bounce (punctual lights, the
// default light, the AO rays, an emissive triangle, the environment): the
// stride of the shadow index, and what limits a wave's paths.
uint32_t shadow_rays_per_bounce(const gpu::RenderParams& params);
// The last bounce whose rays a wave traces: --bounces for path, 1 for
// direct, 0 for the inspection views, one less where the last bounce's
// continuation is never traced (no emission, no environment).
uint32_t last_bounce(const gpu::RenderParams& params, uint32_t features);
// Throws vkrt::Error naming the parameter that is out of range.
void check_render_params(const gpu::RenderParams& params);

struct RenderProgress {
  uint64_t samples_done = 0;   // camera samples (pixels x spp) so far
  uint64_t samples_total = 0;
  double elapsed_ms = 0;       // wall time since the render started (after the kernels compiled)
  double gpu_ms = 0;           // the dispatches' timestamps so far (Mrays/s is rays / GPU time everywhere)
  uint64_t rays_done = 0;      // rays of every kind traced so far, as counted by the shader
};

struct RenderOutput {
  Image image;                       // linear colour, alpha 1
  std::vector<gpu::AovPixel> aov;    // per pixel when params.write_aov
  std::vector<uint32_t> display;     // RGBA8 of the display pass, when render() was given one
  gpu::RenderStats stats{};
  double gpu_ms = 0;                 // sum of the submissions' timestamps
  uint64_t dispatches = 0;           // record() calls (tiles x sample passes)
  uint64_t waves = 0;                // waves of at most paths_in_flight() paths
  // Per stage (generate, trace, shade, queue, shadow, resolve, accumulate),
  // GPU ms summed over the render, when the pass times its stages.
  std::map<std::string, double> stage_ms;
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

// What one render reads and writes, bound for the pass: descriptor sets
// over the structure, the shading data, the target and the pass's queues,
// and the parameter buffer. Valid while they live.
class RenderBinding {
 public:
  const RenderTarget& target() const { return *target_; }

 private:
  friend class RenderPass;
  const GpuAccel* accel_ = nullptr;
  uint32_t features_ = 0;
  TraceAccess access_ = TraceAccess::Bindings;
  uint32_t alpha_flags_ = 0;            // TRACE_FLAG_ALPHA_*: the scene's alpha test reads textures, colours
  gpu::RenderParams params_{};          // of the last record_params
  DescriptorSet wavefront_set_;
  DescriptorSet trace_set_;             // the render's rays; counters into the target's stats
  DescriptorSet aov_trace_set_;         // the AOV rays; their counters apart (not the render's rays)
  Buffer params_buffer_;
  const RenderTarget* target_ = nullptr;
};

class RenderPass {
 public:
  // `tests`: the ray/triangle and ray/box tests of its traversals;
  // `paths_in_flight`: the queues' capacity (wavefront.h).
  explicit RenderPass(Context& context, IntersectTests tests = {},
                      uint32_t paths_in_flight = gpu::WAVEFRONT_DEFAULT_PATHS);
  ~RenderPass();

  // `feature_mask` leaves features of the scene out of the shading (the
  // viewer's fast kernels while the scene's compile: FAST_FEATURES).
  RenderBinding bind(const GpuAccel& accel, const ShadingBuffers& shading, const RenderTarget& target,
                     uint32_t feature_mask = ~0u);
  // Records writing `params` into the binding's parameter buffer, between
  // barriers (earlier dispatches finish reading the old parameters first).
  // Checks them first (check_render_params) and that the image fits the
  // target (a smaller one renders into its top-left corner: the viewer's preview).
  void record_params(VkCommandBuffer cmd, RenderBinding& binding, const gpu::RenderParams& params);
  // Records samples [tile.sample_begin, + sample_count) of the pixels
  // [tile.tile_first, + tile_pixels) with the binding's last parameters, in
  // waves. The pixels' sums restart at sample_begin 0.
  void record(VkCommandBuffer cmd, const RenderBinding& binding, const gpu::RenderTile& tile);

  // The pipelines record() runs for `params` over this structure and
  // shading (the heaviest first).
  std::vector<KernelRequest> kernels(const GpuAccel& accel, const ShadingBuffers& shading,
                                     const gpu::RenderParams& params) const;
  // Whether they are all compiled (the shading's features masked by
  // `feature_mask`, as bind() would); starts the compiles of those that are
  // not, in the background (KernelCache::try_get). Never waits.
  bool ready(const GpuAccel& accel, const ShadingBuffers& shading, const gpu::RenderParams& params,
             uint32_t feature_mask = ~0u);
  // The same before the structure exists (vkrt render starts the compiles,
  // then builds the structure meanwhile).
  bool ready(Accel accel, uint32_t features, const gpu::RenderParams& params);
  // The names of the render's kernels that are not ready and not in a
  // cache (KernelCache::uncached): what the first run on a machine compiles.
  std::vector<std::string> uncached_kernels(Accel accel, uint32_t features, const gpu::RenderParams& params);
  // Compiles them, in parallel, and waits; `done(label, ms)` per kernel compiled.
  void prepare(const GpuAccel& accel, const ShadingBuffers& shading, const gpu::RenderParams& params,
               const std::function<void(const std::string&, double)>& done = {});

  // The headless render: params.spp samples of every pixel into a new
  // target, one submission per record() of the plan (tiles of at most
  // `paths_per_call` camera samples); `progress` (optional) is called
  // after every submission. With `display`, the display pass runs at the
  // end and its RGBA8 image is read back too (RenderOutput::display).
  // Throws vkrt::Error on invalid parameters. The kernels are prepared
  // first (compile time is not render time).
  // The sample passes run over the whole image in turn (every tile gets
  // pass k before any gets pass k + 1), so a render stopped by `stop`
  // (checked after each submission: vkrt render's SIGINT/SIGTERM) is a whole
  // image whose pixels hold spp_min or spp_max samples, each the weighted
  // mean of its own.
  RenderOutput render(const GpuAccel& accel, const ShadingBuffers& shading, const gpu::RenderParams& params,
                      uint64_t paths_per_call = gpu::WAVEFRONT_DEFAULT_PATHS,
                      const std::function<void(const RenderProgress&)>& progress = {},
                      const gpu::DisplayPush* display = nullptr, const std::atomic<bool>* stop = nullptr);

  // Times every stage of the waves render() records (RenderOutput::stage_ms).
  void set_stage_timing(bool on) { time_stages_ = on; }
  uint32_t paths_in_flight() const { return capacity_; }
  // Device bytes of the queues and path states (allocated at the first bind).
  uint64_t state_bytes() const;
  // Device bytes the queues of `paths_in_flight` paths take.
  static uint64_t state_bytes_for(uint32_t paths_in_flight);

 private:
  struct State;
  struct Wave {
    uint32_t first, pixels, sample_begin, sample_count;
    bool aov;
  };
  static LayoutDesc layout_desc();
  KernelRequest stage(Kernel kernel, uint32_t features = 0) const;
  std::vector<KernelRequest> kernels(Accel accel, uint32_t features, const gpu::RenderParams& params) const;
  void ensure_state();
  void record_wave(VkCommandBuffer cmd, const RenderBinding& binding, const Wave& wave);
  void mark(VkCommandBuffer cmd, const char* stage);
  Context& context_;
  TracePass trace_;
  DescriptorLayout& layout_;
  uint32_t capacity_;
  uint32_t shadow_capacity_;
  std::unique_ptr<State> state_;      // the queues and path states, on the first bind
  std::unique_ptr<DisplayPass> display_;  // for render(), on first use
  bool time_stages_ = false;
  GpuTimer* timer_ = nullptr;         // render()'s, while it records with stage timing
};

}  // namespace vkrt
