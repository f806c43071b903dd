#include "gpu/render_pass.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "check.hpp"
#include "filter.h"
#include "sampling.h"
#include "vk/gpu_timer.hpp"

namespace vkrt {

static_assert(gpu::WAVEFRONT_WORKGROUP_SIZE == gpu::TRACE_WORKGROUP_SIZE,
              "wf_queue sizes the trace kernels' indirect dispatches in wavefront workgroups");

// --- Work split ----------------------------------------------------------------

// An upper bound of the rays one camera sample traces (wf_shade.comp):
// the camera ray, and per bounce a shadow ray per punctual light, the
// default light's (and its AO rays, direct), one to an emissive triangle,
// one to the environment, and the continuation ray (not on the last
// bounce when there is nothing for it to find: no emission, no environment).
uint64_t rays_per_sample(const gpu::RenderParams& p) {
  if (p.view_mode != gpu::VIEW_SHADED) return 1;
  const bool path = p.integrator == gpu::INTEGRATOR_PATH;
  const uint64_t bounces = path ? p.max_bounces : 1;
  const bool emission = p.emitters.count > 0;
  const bool env = p.environment.power > 0.0f && !(!path && p.default_light);
  uint64_t per_bounce = shadow_rays_per_bounce(p) + 1;
  uint64_t last_continuation = (emission || env) ? 0 : 1;  // the last bounce's continuation is not traced
  return 1 + bounces * per_bounce - last_continuation;
}

uint32_t shadow_rays_per_bounce(const gpu::RenderParams& p) {
  if (p.view_mode != gpu::VIEW_SHADED) return 0;
  const bool path = p.integrator == gpu::INTEGRATOR_PATH;
  const bool ambient_sky = !path && p.default_light;
  const bool env = p.environment.power > 0.0f && !ambient_sky;
  const bool emission = p.emitters.count > 0;
  uint64_t shadow = p.shadows ? uint64_t(p.light_count) + (emission ? 1 : 0) + (env ? 1 : 0) + (p.default_light ? 1 : 0) : 0;
  uint64_t ao = ambient_sky ? p.ao_samples : 0;
  return uint32_t(std::min<uint64_t>(shadow + ao, UINT32_MAX));
}

uint32_t last_bounce(const gpu::RenderParams& p, uint32_t features) {
  if (p.view_mode != gpu::VIEW_SHADED) return 0;
  const bool path = p.integrator == gpu::INTEGRATOR_PATH;
  const uint32_t bounces = path ? p.max_bounces : 1;
  const bool env_lights = p.environment.power > 0.0f && !(!path && p.default_light);
  // wf_shade traces no continuation after bounce `bounces - 1` when there is
  // nothing for it to find (no emission, no environment).
  const bool last_traced = (features & gpu::RENDER_FEATURE_EMISSION) != 0 || env_lights;
  return bounces == 0 || last_traced ? bounces : bounces - 1;
}

RenderPlan plan_render(const gpu::RenderParams& p, uint64_t paths_per_call) {
  uint64_t samples_budget = std::max<uint64_t>(paths_per_call, 1);
  uint64_t pixels = uint64_t(p.width) * p.height;
  uint64_t tile = std::min({samples_budget, pixels, uint64_t(MAX_TILE_PIXELS)});
  uint64_t per_pass = std::clamp<uint64_t>(samples_budget / tile, 1, std::min(p.spp, MAX_SAMPLES_PER_PASS));
  RenderPlan plan;
  plan.tile_pixels = uint32_t(tile);
  plan.samples_per_pass = uint32_t(per_pass);
  uint64_t tiles = (pixels + tile - 1) / tile, passes = (p.spp + per_pass - 1) / per_pass;
  plan.dispatches = tiles * passes;
  return plan;
}

void check_render_params(const gpu::RenderParams& p) {
  if (p.width == 0 || p.height == 0 || p.width > 16384 || p.height > 16384)
    throw Error("image size " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                " is out of range (1 to 16384 on each side)");
  if (p.spp == 0 || p.spp > (1u << 20)) throw Error("samples per pixel must be 1 to 1048576, not " + std::to_string(p.spp));
  if (p.ao_samples > 1024) throw Error("ambient-occlusion rays per sample must be 0 to 1024");
  if (!(p.ao_distance > 0.0f) || !std::isfinite(p.ao_distance)) throw Error("ambient-occlusion distance must be positive");
  if (p.sampler_kind > gpu::SAMPLER_SOBOL || p.filter_kind > gpu::FILTER_GAUSSIAN) throw Error("unknown sampler or filter");
  if (p.view_mode >= gpu::VIEW_MODE_COUNT) throw Error("unknown view mode " + std::to_string(p.view_mode));
  if (p.integrator > gpu::INTEGRATOR_PATH) throw Error("unknown integrator " + std::to_string(p.integrator));
  if (p.max_bounces > 1024) throw Error("bounces must be 0 to 1024, not " + std::to_string(p.max_bounces));
}

// --- Outputs -------------------------------------------------------------------

uint64_t RenderOutput::primary_rays() const { return uint64_t(stats.primary_hi) << 32 | stats.primary_lo; }
uint64_t RenderOutput::shadow_rays() const { return uint64_t(stats.shadow_hi) << 32 | stats.shadow_lo; }
uint64_t RenderOutput::ao_rays() const { return uint64_t(stats.ao_hi) << 32 | stats.ao_lo; }
uint64_t RenderOutput::bounce_rays() const { return uint64_t(stats.bounce_hi) << 32 | stats.bounce_lo; }
uint64_t RenderOutput::nodes_visited() const { return uint64_t(stats.nodes_hi) << 32 | stats.nodes_lo; }
uint64_t RenderOutput::tris_tested() const { return uint64_t(stats.tris_hi) << 32 | stats.tris_lo; }

// --- The queues ----------------------------------------------------------------

// The wavefront's buffers for `capacity` paths in flight (wavefront.h).
struct RenderPass::State {
  Buffer paths, rays, ray_seeds, ray_paths, hits, hit_info, shadow_light, shadow_index, queues, aov_records;
  Buffer aov_stats;  // the AOV rays' traversal counters, kept out of the render's
  uint64_t bytes = 0;
};

namespace {

struct StateSizes {
  uint64_t paths, rays, ray_paths, hits, shadow, aov;
};

StateSizes state_sizes(uint32_t capacity) {
  const uint64_t p = capacity, s = uint64_t(capacity) * gpu::WAVEFRONT_SHADOW_SLOTS;
  return {p, 2 * p + s, 2 * p, std::max(p, s), s, p};
}

// Compute (and transfer) writes -> compute reads and writes and the next
// indirect dispatch's read of its workgroup counts.
void stage_barrier(VkCommandBuffer cmd) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_INDIRECT_COMMAND_READ_BIT |
                          VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT |
                           VK_PIPELINE_STAGE_TRANSFER_BIT,
                       0, 1, &barrier, 0, nullptr, 0, nullptr);
}

// The byte offset of queue q's dispatch size in WavefrontQueues.
VkDeviceSize groups_offset(uint32_t q) { return offsetof(gpu::WavefrontQueues, groups) + q * sizeof(glm::uvec4); }

}  // namespace

uint64_t RenderPass::state_bytes_for(uint32_t capacity) {
  const StateSizes n = state_sizes(capacity);
  return n.paths * sizeof(gpu::PathState) + n.rays * (sizeof(gpu::Ray) + 4) + n.ray_paths * 4 +
         n.hits * sizeof(gpu::Hit) + n.paths * sizeof(gpu::TraceHitInfo) + n.shadow * (16 + 4) +
         sizeof(gpu::WavefrontQueues) + n.aov * sizeof(gpu::AovPixel) + sizeof(gpu::TraceStats);
}

uint64_t RenderPass::state_bytes() const { return state_ ? state_->bytes : 0; }

void RenderPass::ensure_state() {
  if (state_) return;
  const StateSizes n = state_sizes(capacity_);
  auto make = [&](uint64_t bytes, const char* name, VkBufferUsageFlags extra = 0) {
    Buffer b(context_, bytes, STORAGE_USAGE | extra, MemoryKind::DeviceLocal);
    context_.name_object(uint64_t(b.get()), VK_OBJECT_TYPE_BUFFER, std::string("wavefront ") + name);
    return b;
  };
  auto s = std::make_unique<State>();
  s->paths = make(n.paths * sizeof(gpu::PathState), "paths");
  s->rays = make(n.rays * sizeof(gpu::Ray), "rays");
  s->ray_seeds = make(n.rays * 4, "ray seeds");
  s->ray_paths = make(n.ray_paths * 4, "ray paths");
  s->hits = make(n.hits * sizeof(gpu::Hit), "hits");
  s->hit_info = make(n.paths * sizeof(gpu::TraceHitInfo), "hit info");
  s->shadow_light = make(n.shadow * 16, "shadow light");
  s->shadow_index = make(n.shadow * 4, "shadow index");
  s->queues = make(sizeof(gpu::WavefrontQueues), "queues", VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
  s->aov_records = make(n.aov * sizeof(gpu::AovPixel), "AOV records");
  s->aov_stats = make(sizeof(gpu::TraceStats), "AOV ray counters");
  s->bytes = state_bytes_for(capacity_);
  context_.submit_and_wait([&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, s->queues.get(), 0, VK_WHOLE_SIZE, 0); });
  state_ = std::move(s);
}

// --- The pass ------------------------------------------------------------------

LayoutDesc RenderPass::layout_desc() {
  LayoutDesc d{"wavefront", std::vector<VkDescriptorType>(gpu::WF_BINDINGS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
               std::vector<VkFormat>(gpu::WF_BINDINGS, VK_FORMAT_UNDEFINED), uint32_t(sizeof(gpu::WavefrontPush))};
  const std::pair<uint32_t, VkFormat> images[] = {{gpu::WF_BINDING_ACCUM, VK_FORMAT_R32G32B32A32_SFLOAT},
                                                  {gpu::WF_BINDING_AOV_HIT, VK_FORMAT_R32G32B32A32_UINT},
                                                  {gpu::WF_BINDING_AOV_NORMAL, VK_FORMAT_R32G32B32A32_UINT},
                                                  {gpu::WF_BINDING_AOV_ALBEDO, VK_FORMAT_R32G32B32A32_SFLOAT}};
  for (auto [binding, format] : images) {
    d.types[binding] = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    d.image_formats[binding] = format;
  }
  return d;
}

RenderPass::RenderPass(Context& context, IntersectTests tests, uint32_t paths_in_flight)
    : context_(context),
      trace_(context, tests),
      layout_(kernel_cache(context).layout(layout_desc())),
      capacity_(std::max(paths_in_flight, 1u)),
      shadow_capacity_(std::max(paths_in_flight, 1u) * gpu::WAVEFRONT_SHADOW_SLOTS) {}

RenderPass::~RenderPass() = default;

KernelRequest RenderPass::stage(Kernel kernel, uint32_t features) const {
  KernelRequest r{&layout_, kernel, {}};
  if (kernel == Kernel::wf_shade || kernel == Kernel::wf_shade_address)
    r.constants.push_back({gpu::RENDER_SPEC_FEATURES, features});
  return r;
}

std::vector<KernelRequest> RenderPass::kernels(Accel accel, uint32_t features, const gpu::RenderParams& params) const {
  const TraceAccess access = default_access(context_);
  const bool alpha = (features & gpu::RENDER_FEATURE_ALPHA) != 0;
  // Two levels trace their own kernel and report no BVH depth.
  const bool two_level = (features & gpu::RENDER_FEATURE_INSTANCES) != 0;
  const TraceVariant variant{access, TraceKernel::PerRay, alpha,
                             params.view_mode == gpu::VIEW_BVH_DEPTH && !two_level, two_level};
  const Kernel shade = access == TraceAccess::Addresses ? Kernel::wf_shade_address : Kernel::wf_shade;
  // The heaviest first: a parallel compile starts them first.
  std::vector<KernelRequest> out = {stage(shade, features), trace_.request(accel, variant), stage(Kernel::wf_generate),
                                    stage(Kernel::wf_accumulate)};
  if (params.view_mode == gpu::VIEW_SHADED) {
    out.push_back(stage(Kernel::wf_queue));
    out.push_back(stage(Kernel::wf_resolve));
  }
  return out;
}

std::vector<KernelRequest> RenderPass::kernels(const GpuAccel& accel, const ShadingBuffers& shading,
                                               const gpu::RenderParams& params) const {
  return kernels(accel.accel, shading.features, params);
}

bool RenderPass::ready(const GpuAccel& accel, const ShadingBuffers& shading, const gpu::RenderParams& params,
                       uint32_t feature_mask) {
  return ready(accel.accel, shading.features & (feature_mask | gpu::RENDER_FEATURE_INSTANCES), params);
}

bool RenderPass::ready(Accel accel, uint32_t features, const gpu::RenderParams& params) {
  bool all = true;
  for (const KernelRequest& r : kernels(accel, features, params)) all = kernel_cache(context_).try_get(r) != nullptr && all;
  return all;
}

std::vector<std::string> RenderPass::uncached_kernels(Accel accel, uint32_t features, const gpu::RenderParams& params) {
  return kernel_cache(context_).uncached(kernels(accel, features, params));
}

void RenderPass::prepare(const GpuAccel& accel, const ShadingBuffers& shading, const gpu::RenderParams& params,
                         const std::function<void(const std::string&, double)>& done) {
  const std::vector<KernelRequest> requests = kernels(accel, shading, params);
  kernel_cache(context_).prepare(requests, done);
}

RenderBinding RenderPass::bind(const GpuAccel& accel, const ShadingBuffers& shading, const RenderTarget& target,
                               uint32_t feature_mask) {
  ensure_state();
  const State& s = *state_;
  RenderBinding b;
  b.accel_ = &accel;
  b.features_ = shading.features & (feature_mask | gpu::RENDER_FEATURE_INSTANCES);
  CHECK_MSG(accel.two_level() == shading.has(gpu::RENDER_FEATURE_INSTANCES),
            "a two-level structure is shaded with its instances' shading (upload_shading's two_levels), and only it");
  CHECK_MSG(!accel.two_level() || accel.top->instance_count == 0 || accel.top->shading.size() > 0,
            "a two-level structure is rendered from a build for rendering (build_two_level's for_rendering)");
  // Device addresses where the device has them (faster on lavapipe, the
  // same image: docs/traversal.md), for the trace and the shading kernels.
  b.access_ = default_access(context_);
  if (b.features_ & gpu::RENDER_FEATURE_ALPHA)
    b.alpha_flags_ = (shading.has(gpu::RENDER_FEATURE_TEXTURES) ? gpu::TRACE_FLAG_ALPHA_TEXTURES : 0u) |
                     (shading.has(gpu::RENDER_FEATURE_COLORS) ? gpu::TRACE_FLAG_ALPHA_COLORS : 0u);
  b.target_ = &target;
  b.params_buffer_ = Buffer(context_, sizeof(gpu::RenderParams), STORAGE_USAGE, MemoryKind::DeviceLocal);
  context_.name_object(uint64_t(b.params_buffer_.get()), VK_OBJECT_TYPE_BUFFER, "render params");
  const Buffer& placeholder = placeholder_buffer(context_);
  // Through addresses the triangle binding is unused: a placeholder takes
  // it (the structure may exceed maxStorageBufferRange).
  const Buffer& triangles =
      b.access_ == TraceAccess::Addresses || accel.triangles.size() == 0 ? placeholder : accel.triangles;
  Binding bindings[] = {&b.params_buffer_,       &triangles,          &shading.material_ids, &shading.materials,
                        &shading.normals,        &shading.tangents,   &shading.texcoords,    &shading.colors,
                        &shading.textures,       &shading.texels,     &shading.lights,       &shading.emitters,
                        &shading.emitter_table,  &shading.env_texels, &shading.env_marginal, &shading.env_conditional,
                        &s.paths,                &s.rays,             &s.ray_seeds,          &s.ray_paths,
                        &s.hits,                 &s.hit_info,         &s.shadow_light,       &s.shadow_index,
                        &s.queues,               &s.aov_records,      &target.stats(),       &target.accum(),
                        &target.aov_hit(),       &target.aov_normal(), &target.aov_albedo(),
                        accel.two_level() && accel.top->shading.size() > 0 ? &accel.top->shading : &placeholder};
  static_assert(std::size(bindings) == gpu::WF_BINDINGS);
  b.wavefront_set_ = layout_.allocate(std::span<const Binding>(bindings));
  AlphaTestBuffers alpha{&shading.material_ids, &shading.materials, &shading.texcoords,
                         &shading.colors,       &shading.textures,  &shading.texels,   b.alpha_flags_};
  TraceBuffers trace{&s.rays, &s.hits, &target.stats(), &s.hit_info, &s.queues, &s.ray_seeds, &alpha};
  b.trace_set_ = trace_.bind(accel, trace, b.access_);
  trace.stats = &s.aov_stats;
  b.aov_trace_set_ = trace_.bind(accel, trace, b.access_);
  return b;
}

void RenderPass::record_params(VkCommandBuffer cmd, RenderBinding& binding, const gpu::RenderParams& params) {
  check_render_params(params);
  CHECK_MSG(params.width <= binding.target().width() && params.height <= binding.target().height(),
            "render parameters for a larger image than the target");
  CHECK_MSG(!params.write_aov || binding.target().has_aovs(), "AOVs asked of a target without AOV images");
  const uint32_t stride = shadow_rays_per_bounce(params);
  if (stride > shadow_capacity_)
    throw Error("a path adds up to " + std::to_string(stride) + " shadow rays per bounce (lights and AO rays), more " +
                "than the renderer's shadow queue holds (" + std::to_string(shadow_capacity_) + ")");
  gpu::RenderParams with_address = params;
  with_address.triangles_address =
      binding.access_ == TraceAccess::Addresses && binding.accel_->triangles.size()
          ? binding.accel_->triangles.address_words()
          : glm::uvec2(0);
  compute_barrier(cmd);  // dispatches reading the old parameters -> the update
  vkCmdUpdateBuffer(cmd, binding.params_buffer_.get(), 0, sizeof with_address, &with_address);
  compute_barrier(cmd);  // the update -> the dispatches
  binding.params_ = with_address;
}

void RenderPass::mark(VkCommandBuffer cmd, const char* stage) {
  if (timer_) timer_->mark(cmd, stage);
}

void RenderPass::record(VkCommandBuffer cmd, const RenderBinding& binding, const gpu::RenderTile& tile) {
  const gpu::RenderParams& p = binding.params_;
  const uint32_t stride = shadow_rays_per_bounce(p);
  // Paths per wave: the queues' capacity, and the shadow queue's for the
  // most shadow rays a path can add.
  const uint32_t wave_paths = stride == 0 ? capacity_ : std::min(capacity_, shadow_capacity_ / stride);
  const bool aov = p.write_aov != 0 && tile.sample_begin == 0;
  const uint32_t end = tile.tile_first + tile.tile_pixels;
  if (tile.sample_count == 0) return;
  if (tile.sample_count <= wave_paths) {
    const uint32_t per_wave = wave_paths / tile.sample_count;
    for (uint32_t first = tile.tile_first; first < end; first += per_wave)
      record_wave(cmd, binding, {first, std::min(per_wave, end - first), tile.sample_begin, tile.sample_count, aov});
  } else {  // more samples than a wave holds: pixel by pixel, in sample order
    for (uint32_t pixel = tile.tile_first; pixel < end; ++pixel)
      for (uint32_t s = 0; s < tile.sample_count; s += wave_paths)
        record_wave(cmd, binding,
                    {pixel, 1, tile.sample_begin + s, std::min(wave_paths, tile.sample_count - s), aov && s == 0});
  }
}

void RenderPass::record_wave(VkCommandBuffer cmd, const RenderBinding& b, const Wave& w) {
  const gpu::RenderParams& p = b.params_;
  KernelCache& cache = kernel_cache(context_);
  const std::vector<KernelRequest> requests = kernels(b.accel_->accel, b.features_, p);
  ComputePipeline& shade = cache.get(requests[0]);
  ComputePipeline& trace = cache.get(requests[1]);
  ComputePipeline& generate = cache.get(requests[2]);
  ComputePipeline& accumulate = cache.get(requests[3]);
  const bool shaded = p.view_mode == gpu::VIEW_SHADED;
  const uint32_t stride = shadow_rays_per_bounce(p);
  const bool shadows = shaded && stride > 0;
  ComputePipeline* queue = shaded ? &cache.get(requests[4]) : nullptr;
  ComputePipeline* resolve = shaded ? &cache.get(requests[5]) : nullptr;
  const Buffer& queues = state_->queues;

  gpu::WavefrontPush push{};
  push.tile_first = w.first;
  push.tile_pixels = w.pixels;
  push.sample_begin = w.sample_begin;
  push.sample_count = w.sample_count;
  push.capacity = capacity_;
  push.shadow_capacity = shadow_capacity_;
  push.shadow_stride = std::max(stride, 1u);
  push.max_groups_x = context_.info().max_workgroup_count_x;
  const uint32_t trace_flags = gpu::TRACE_FLAG_QUEUE | b.alpha_flags_;
  auto trace_push = [&](uint32_t queue_index, uint32_t flags) {
    gpu::TracePush t = trace_.push(*b.accel_, b.access_, queue_index == gpu::WF_QUEUE_SHADOW ? shadow_capacity_ : capacity_,
                                   flags);
    t.ray_base = queue_index * capacity_;
    t.count_index = queue_index;
    return t;
  };

  push.seeds = b.alpha_flags_ != 0 || (b.features_ & gpu::RENDER_FEATURE_ALPHA) ? 1u : 0u;
  stage_barrier(cmd);  // the previous wave (or frame) is done with the queues
  if (w.aov) {  // the tile's pixel-centre rays first: their records for the film
    push.mode = gpu::WF_GENERATE_AOV;
    generate.dispatch(cmd, b.wavefront_set_, &push, w.pixels, gpu::WAVEFRONT_WORKGROUP_SIZE);
    stage_barrier(cmd);
    const gpu::TracePush t = trace_push(0, trace_flags | gpu::TRACE_FLAG_HIT_INFO);
    trace.dispatch_indirect(cmd, b.aov_trace_set_, &t, queues, groups_offset(0));
    stage_barrier(cmd);
    push.queue = 0;
    push.depth = 0;
    shade.dispatch_indirect(cmd, b.wavefront_set_, &push, queues, groups_offset(0));
    stage_barrier(cmd);
    mark(cmd, "aov");
  }
  push.mode = gpu::WF_GENERATE_CAMERA;
  generate.dispatch(cmd, b.wavefront_set_, &push, uint64_t(w.pixels) * w.sample_count, gpu::WAVEFRONT_WORKGROUP_SIZE);
  stage_barrier(cmd);
  mark(cmd, "generate");
  const uint32_t last = last_bounce(p, b.features_);
  uint32_t q = 0;
  for (uint32_t depth = 0; depth <= last; ++depth) {
    const gpu::TracePush closest = trace_push(q, trace_flags | gpu::TRACE_FLAG_HIT_INFO);
    trace.dispatch_indirect(cmd, b.trace_set_, &closest, queues, groups_offset(q));
    stage_barrier(cmd);
    mark(cmd, "trace");
    push.queue = q;
    push.depth = depth;
    shade.dispatch_indirect(cmd, b.wavefront_set_, &push, queues, groups_offset(q));
    stage_barrier(cmd);
    mark(cmd, "shade");
    if (!shaded) break;
    gpu::WavefrontPush bookkeeping = push;
    bookkeeping.mode = gpu::WF_QUEUE_PREPARE;
    queue->dispatch_groups(cmd, b.wavefront_set_, &bookkeeping, 1);
    stage_barrier(cmd);
    mark(cmd, "queue");
    if (shadows) {
      const gpu::TracePush any = trace_push(gpu::WF_QUEUE_SHADOW, trace_flags | gpu::TRACE_FLAG_ANY_HIT);
      trace.dispatch_indirect(cmd, b.trace_set_, &any, queues, groups_offset(gpu::WF_QUEUE_SHADOW));
      stage_barrier(cmd);
      mark(cmd, "shadow");
      resolve->dispatch_indirect(cmd, b.wavefront_set_, &push, queues, groups_offset(q));
      stage_barrier(cmd);
      mark(cmd, "resolve");
    }
    bookkeeping.mode = gpu::WF_QUEUE_RESET;
    queue->dispatch_groups(cmd, b.wavefront_set_, &bookkeeping, 1);
    stage_barrier(cmd);
    mark(cmd, "queue");
    q = 1 - q;
  }
  push.aov = w.aov ? 1u : 0u;
  accumulate.dispatch(cmd, b.wavefront_set_, &push, w.pixels, gpu::WAVEFRONT_WORKGROUP_SIZE);
  mark(cmd, "accumulate");
}

RenderOutput RenderPass::render(const GpuAccel& accel, const ShadingBuffers& shading, const gpu::RenderParams& params,
                                uint64_t paths_per_call, const std::function<void(const RenderProgress&)>& progress,
                                const gpu::DisplayPush* display, const std::atomic<bool>* stop) {
  check_render_params(params);
  RenderPlan plan = plan_render(params, paths_per_call);
  size_t tile_pixels = plan.tile_pixels;
  size_t pixels = size_t(params.width) * params.height;
  RenderTarget target(context_, params.width, params.height, params.write_aov != 0);
  RenderBinding binding = bind(accel, shading, target);
  context_.submit_and_wait([&](VkCommandBuffer cmd) { record_params(cmd, binding, params); });
  prepare(accel, shading, params);

  RenderOutput out;
  RenderProgress state;
  state.samples_total = uint64_t(pixels) * params.spp;
  auto start = std::chrono::steady_clock::now();
  // One mark per stage of every wave of a submission when timing stages.
  const uint64_t marks_per_wave = 3 + 6 * uint64_t(last_bounce(params, shading.features) + 1);
  const uint32_t max_marks = time_stages_ ? uint32_t(std::min<uint64_t>(marks_per_wave * 64, 1u << 16)) : 1;
  GpuTimer timer(context_, max_marks);
  // Sample-major: pass k over every tile, then pass k + 1. Each pixel still
  // accumulates its samples in the same order (the same image bit for bit).
  out.spp_min = out.spp_max = params.spp;
  const uint32_t stride = shadow_rays_per_bounce(params);
  const uint64_t wave_paths = stride == 0 ? capacity_ : std::min(capacity_, shadow_capacity_ / stride);
  for (uint32_t s0 = 0; s0 < params.spp && !out.interrupted; s0 += plan.samples_per_pass) {
    const uint32_t count = std::min(plan.samples_per_pass, params.spp - s0);
    for (size_t first = 0; first < pixels; first += tile_pixels) {
      uint32_t invocations = uint32_t(std::min(tile_pixels, pixels - first));
      gpu::RenderTile tile{uint32_t(first), invocations, s0, count};
      const uint64_t tile_waves = count <= wave_paths
                                      ? (invocations + wave_paths / count - 1) / (wave_paths / count)
                                      : uint64_t(invocations) * ((count + wave_paths - 1) / wave_paths);
      const bool timed = time_stages_ && tile_waves * marks_per_wave < max_marks;
      context_.submit_and_wait([&](VkCommandBuffer cmd) {
        timer.reset(cmd);
        timer_ = timed ? &timer : nullptr;
        record(cmd, binding, tile);
        timer_ = nullptr;
        if (!timed) timer.mark(cmd, "render");
      });
      out.gpu_ms += timer.total_ms();
      if (timed)
        for (const auto& [name, ms] : timer.pass_ms()) out.stage_ms[name] += ms;
      out.dispatches++;
      out.waves += tile_waves;
      state.samples_done += uint64_t(invocations) * tile.sample_count;
      if (progress) {
        // The rays counted by the shader so far (the same counters as the
        // final figure), not an estimate: paths end early by Russian
        // roulette or on a miss, so rays per sample is only a bound.
        RenderOutput so_far;
        so_far.stats = target.download_stats(context_);
        state.rays_done = so_far.rays();
        state.gpu_ms = out.gpu_ms;
        state.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        progress(state);
      }
      const bool last = s0 + count >= params.spp && first + invocations >= pixels;
      if (stop && stop->load() && !last) {  // stopped: tiles before this one hold one more pass
        out.interrupted = true;
        out.spp_min = first + invocations >= pixels ? s0 + count : s0;
        out.spp_max = s0 + count;
        break;
      }
    }
  }
  out.samples_done = state.samples_done;
  if (display) {
    if (!display_) display_ = std::make_unique<DisplayPass>(context_);
    DescriptorSet set = display_->bind(target);
    context_.submit_and_wait([&](VkCommandBuffer cmd) { display_->record(cmd, target, set, *display); });
    out.display = target.download_display(context_);
  }
  out.image = target.download_linear(context_);
  if (params.write_aov) out.aov = target.download_aov(context_);
  out.stats = target.download_stats(context_);
  return out;
}

}  // namespace vkrt
