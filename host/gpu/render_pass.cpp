#include "gpu/render_pass.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "check.hpp"
#include "render.spv.h"
#include "render_wide4.spv.h"
#include "render_wide8.spv.h"
#include "render_address.spv.h"
#include "render_address_wide4.spv.h"
#include "render_address_wide8.spv.h"
#include "render_grid.spv.h"
#include "render_grid_address.spv.h"
#include "render_kdropes.spv.h"
#include "render_kdropes_address.spv.h"
#include "render_kdtree.spv.h"
#include "render_kdtree_address.spv.h"
#include "render_none.spv.h"
#include "render_none_address.spv.h"
#include "render_octree.spv.h"
#include "render_octree_address.spv.h"
#include "filter.h"
#include "sampling.h"
#include "shading.h"
#include "vk/gpu_timer.hpp"

namespace vkrt {

// --- Shading data ------------------------------------------------------------

namespace {

// A storage buffer of `data`, or a 16-byte placeholder for a binding the
// scene does not use (its feature is compiled out).
template <typename T>
Buffer storage_or_placeholder(Context& context, const std::vector<T>& data) {
  if (data.empty()) return Buffer(context, 16, STORAGE_USAGE, MemoryKind::DeviceLocal);
  return make_storage_buffer(context, std::span<const T>(data));
}

}  // namespace

GpuShading upload_shading(Context& context, const Scene& scene, const RenderSettings& settings) {
  return upload_shading(context, scene, make_shading_data(scene, settings));
}

GpuShading upload_shading(Context& context, const Scene& scene, const ShadingData& data) {
  uint64_t texel_bytes = uint64_t(data.texels.size()) * 4, limit = context.info().max_storage_buffer_range;
  if (texel_bytes > limit)
    throw Error(scene.source + ": its textures (with their mip levels) need " + std::to_string(texel_bytes) +
                " bytes, more than the device's maxStorageBufferRange of " + std::to_string(limit));
  GpuShading out;
  out.features = data.features;
  out.material_ids = storage_or_placeholder(context, scene.material_ids);
  out.materials = storage_or_placeholder(context, data.materials);
  out.normals = storage_or_placeholder(context, data.normals);
  out.tangents = storage_or_placeholder(context, data.tangents);
  out.texcoords = storage_or_placeholder(context, data.texcoords);
  out.colors = storage_or_placeholder(context, data.colors);
  out.textures = storage_or_placeholder(context, data.textures);
  out.texels = storage_or_placeholder(context, data.texels);
  const LightingData& l = data.lighting;
  out.lights = storage_or_placeholder(context, l.lights);
  out.emitters = storage_or_placeholder(context, l.emitters);
  out.emitter_table = storage_or_placeholder(context, l.distribution.table);
  out.env_texels = storage_or_placeholder(context, l.environment.texels);
  out.env_marginal = storage_or_placeholder(context, l.environment.marginal_cdf);
  out.env_conditional = storage_or_placeholder(context, l.environment.conditional_cdf);
  out.lighting = l.info;
  return out;
}

// --- Work split ----------------------------------------------------------------

// An upper bound of the rays one camera sample traces (integrator.glsl):
// the camera ray, and per bounce a shadow ray per punctual light, the
// default light's (and its AO rays, direct), one to an emissive triangle,
// one to the environment, and the continuation ray (not on the last
// bounce when there is nothing for it to find: no emission, no environment).
uint64_t rays_per_sample(const gpu::RenderParams& p) {
  if (p.view_mode != gpu::VIEW_SHADED) return 1;
  const bool path = p.integrator == gpu::INTEGRATOR_PATH;
  const uint64_t bounces = path ? p.max_bounces : 1;
  const bool ambient_sky = !path && p.default_light;
  const bool env = p.environment.power > 0.0f && !ambient_sky;
  const bool emission = p.emitters.count > 0;
  uint64_t shadow = p.shadows ? p.light_count + (emission ? 1 : 0) + (env ? 1 : 0) + (p.default_light ? 1 : 0) : 0;
  uint64_t ao = ambient_sky ? p.ao_samples : 0;
  uint64_t per_bounce = shadow + ao + 1;
  uint64_t last_continuation = (emission || env) ? 0 : 1;  // the last bounce's continuation is not traced
  return 1 + bounces * per_bounce - last_continuation;
}

RenderPlan plan_render(const gpu::RenderParams& p, uint64_t budget) {
  uint64_t samples_budget = std::max<uint64_t>(budget / rays_per_sample(p), 1);
  uint64_t pixels = uint64_t(p.width) * p.height;
  // At most 2^20 pixels per tile: bounds the tile buffers at any image size.
  uint64_t tile = std::min({samples_budget, pixels, uint64_t(MAX_TILE_PIXELS)});
  uint64_t per_pass = std::clamp<uint64_t>(samples_budget / tile, 1, std::min(p.spp, MAX_SAMPLES_PER_PASS));
  RenderPlan plan;
  plan.tile_pixels = uint32_t(tile);
  plan.samples_per_pass = uint32_t(per_pass);
  uint64_t tiles = (pixels + tile - 1) / tile, passes = (p.spp + per_pass - 1) / per_pass;
  plan.dispatches = tiles * passes;
  return plan;
}

// --- The pass ------------------------------------------------------------------

uint64_t RenderOutput::primary_rays() const { return uint64_t(stats.primary_hi) << 32 | stats.primary_lo; }
uint64_t RenderOutput::shadow_rays() const { return uint64_t(stats.shadow_hi) << 32 | stats.shadow_lo; }
uint64_t RenderOutput::ao_rays() const { return uint64_t(stats.ao_hi) << 32 | stats.ao_lo; }
uint64_t RenderOutput::bounce_rays() const { return uint64_t(stats.bounce_hi) << 32 | stats.bounce_lo; }
uint64_t RenderOutput::nodes_visited() const { return uint64_t(stats.nodes_hi) << 32 | stats.nodes_lo; }
uint64_t RenderOutput::tris_tested() const { return uint64_t(stats.tris_hi) << 32 | stats.tris_lo; }

RenderPass::RenderPass(Context& context, IntersectTests tests) : context_(context), tests_(tests) {}
RenderPass::~RenderPass() = default;

// One pipeline per (features, integrator, depth tracking, layout or structure, access), made on first use.
ComputePipeline& RenderPass::pipeline(uint32_t features, uint32_t integrator, bool track_depth, BvhLayout layout,
                                      StructureKind structure, bool addresses) {
  uint64_t key = uint64_t(features) << 8 | uint64_t(integrator) << 1 | (track_depth ? 1u : 0u) |
                 uint64_t(layout) << 40 | uint64_t(addresses ? 1 : 0) << 44 | uint64_t(structure) << 48;
  std::unique_ptr<ComputePipeline>& p = pipelines_[key];
  if (!p) {
    std::vector<VkDescriptorType> types(gpu::RENDER_BINDINGS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    for (uint32_t b : {gpu::RENDER_BINDING_ACCUM, gpu::RENDER_BINDING_AOV_HIT, gpu::RENDER_BINDING_AOV_NORMAL,
                       gpu::RENDER_BINDING_AOV_ALBEDO})
      types[b] = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    const auto tests = tests_.constants();
    SpecializationConstant constants[] = {{gpu::RENDER_SPEC_TRACK_DEPTH, track_depth ? 1u : 0u},
                                          {gpu::RENDER_SPEC_FEATURES, features},
                                          {gpu::RENDER_SPEC_INTEGRATOR, integrator},
                                          tests[0],
                                          tests[1]};
    // SPIR-V by [BvhLayout][through addresses].
    static const std::span<const uint32_t> spirv[3][2] = {{render_spv, render_address_spv},
                                                          {render_wide4_spv, render_address_wide4_spv},
                                                          {render_wide8_spv, render_address_wide8_spv}};
    // The other structures by [StructureKind][through addresses] (structures.h).
    static const std::span<const uint32_t> structure_spirv[5][2] = {{render_none_spv, render_none_address_spv},
                                                                    {render_grid_spv, render_grid_address_spv},
                                                                    {render_octree_spv, render_octree_address_spv},
                                                                    {render_kdtree_spv, render_kdtree_address_spv},
                                                                    {render_kdropes_spv, render_kdropes_address_spv}};
    const std::span<const uint32_t> code = structure == StructureKind::Bvh
                                               ? spirv[size_t(layout)][addresses ? 1 : 0]
                                               : structure_spirv[size_t(structure)][addresses ? 1 : 0];
    p = std::make_unique<ComputePipeline>(context_, code, std::move(types),
                                          sizeof(gpu::RenderPush),
                                          std::span<const SpecializationConstant>(constants));
  }
  return *p;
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

RenderBinding RenderPass::bind(const GpuBvh& bvh, const GpuShading& shading, const RenderTarget& target) {
  RenderBinding b;
  b.features_ = shading.features;
  b.layout_ = bvh.layout;
  b.structure_ = bvh.structure;
  b.structure_params_ = bvh.structure_params;
  // Device addresses where the device has them (faster on lavapipe, the
  // same image: docs/traversal.md).
  b.addresses_ = context_.device_addresses_enabled();
  if (b.addresses_) {
    b.nodes_address_ = bvh.nodes.address_words();
    b.triangles_address_ = bvh.triangles.address_words();
  }
  b.target_ = &target;
  b.params_ = Buffer(context_, sizeof(gpu::RenderParams), STORAGE_USAGE, MemoryKind::DeviceLocal);
  context_.name_object(uint64_t(b.params_.get()), VK_OBJECT_TYPE_BUFFER, "render params");
  // Through addresses the node and triangle bindings are unused: a
  // placeholder takes them (the BVH may exceed maxStorageBufferRange).
  const Buffer& nodes = b.addresses_ || bvh.nodes.size() == 0 ? placeholder_buffer(context_) : bvh.nodes;
  const Buffer& triangles = b.addresses_ || bvh.triangles.size() == 0 ? placeholder_buffer(context_) : bvh.triangles;
  std::vector<Binding> bindings = {&nodes,        &triangles,        &shading.material_ids, &shading.materials,
                                   &target.accum(),    &target.aov_hit(),     &target.aov_normal(),  &target.stats(),
                                   &b.params_,         &shading.normals,      &shading.tangents,     &shading.texcoords,
                                   &shading.colors,    &shading.textures,     &shading.texels,       &shading.lights,
                                   &shading.emitters,  &shading.emitter_table, &shading.env_texels,  &shading.env_marginal,
                                   &shading.env_conditional, &target.aov_albedo()};
  CHECK(bindings.size() == gpu::RENDER_BINDINGS);
  b.set_ = pipeline(b.features_, gpu::INTEGRATOR_DIRECT, false, b.layout_, b.structure_, b.addresses_).bind(std::span<const Binding>(bindings));
  return b;
}

void RenderPass::record_params(VkCommandBuffer cmd, RenderBinding& binding, const gpu::RenderParams& params) {
  check_render_params(params);
  CHECK_MSG(params.width <= binding.target().width() && params.height <= binding.target().height(),
            "render parameters for a larger image than the target");
  CHECK_MSG(!params.write_aov || binding.target().has_aovs(), "AOVs asked of a target without AOV images");
  gpu::RenderParams with_addresses = params;
  with_addresses.nodes_address = binding.nodes_address_;
  with_addresses.triangles_address = binding.triangles_address_;
  with_addresses.structure_lo = binding.structure_params_.lo;
  with_addresses.structure_hi = binding.structure_params_.hi;
  with_addresses.structure_cell_size = binding.structure_params_.cell_size;
  with_addresses.structure_res = binding.structure_params_.res;
  compute_barrier(cmd);  // dispatches reading the old parameters -> the update
  vkCmdUpdateBuffer(cmd, binding.params_.get(), 0, sizeof with_addresses, &with_addresses);
  compute_barrier(cmd);  // the update -> the dispatches
  binding.view_mode_ = params.view_mode;
  binding.integrator_ = params.integrator;
}

void RenderPass::record(VkCommandBuffer cmd, const RenderBinding& binding, const gpu::RenderPush& push) {
  // The set was allocated with the layout of the non-tracking variant; the
  // tracking variant's layout is defined identically, hence compatible.
  const ComputePipeline& p =
      pipeline(binding.features_, binding.integrator_, binding.view_mode_ == gpu::VIEW_BVH_DEPTH, binding.layout_,
               binding.structure_, binding.addresses_);
  compute_barrier(cmd);  // the previous dispatch's sums
  p.dispatch(cmd, binding.set_, &push, push.tile_pixels, gpu::RENDER_WORKGROUP_SIZE);
}

RenderOutput RenderPass::render(const GpuBvh& bvh, const GpuShading& shading, const gpu::RenderParams& params,
                                uint64_t budget, const std::function<void(const RenderProgress&)>& progress,
                                const gpu::DisplayPush* display, const std::atomic<bool>* stop) {
  check_render_params(params);
  RenderPlan plan = plan_render(params, budget);
  size_t tile_pixels = plan.tile_pixels;
  size_t pixels = size_t(params.width) * params.height;
  RenderTarget target(context_, params.width, params.height, params.write_aov != 0);
  RenderBinding binding = bind(bvh, shading, target);
  context_.submit_and_wait([&](VkCommandBuffer cmd) { record_params(cmd, binding, params); });

  RenderOutput out;
  RenderProgress state;
  state.samples_total = uint64_t(pixels) * params.spp;
  auto start = std::chrono::steady_clock::now();
  GpuTimer timer(context_, 1);
  // Sample-major: pass k over every tile, then pass k + 1. Each pixel still
  // accumulates its samples in the same order (the same image bit for bit).
  out.spp_min = out.spp_max = params.spp;
  for (uint32_t s0 = 0; s0 < params.spp && !out.interrupted; s0 += plan.samples_per_pass) {
    const uint32_t count = std::min(plan.samples_per_pass, params.spp - s0);
    for (size_t first = 0; first < pixels; first += tile_pixels) {
      uint32_t invocations = uint32_t(std::min(tile_pixels, pixels - first));
      gpu::RenderPush push{uint32_t(first), invocations, s0, count};
      context_.submit_and_wait([&](VkCommandBuffer cmd) {
        timer.reset(cmd);
        record(cmd, binding, push);
        timer.mark(cmd, "render");
      });
      out.gpu_ms += timer.total_ms();
      out.dispatches++;
      state.samples_done += uint64_t(invocations) * push.sample_count;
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
