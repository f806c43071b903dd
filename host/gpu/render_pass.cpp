#include "gpu/render_pass.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "check.hpp"
#include "render.spv.h"
#include "render_normals.spv.h"
#include "render_textured.spv.h"
#include "render_textured_normals.spv.h"
#include "filter.h"
#include "sampling.h"
#include "shading.h"
#include "vk/gpu_timer.hpp"

namespace vkrt {

// --- Shading data ------------------------------------------------------------

namespace {

std::vector<glm::vec4> per_primitive_normals(const Scene& scene) {
  std::vector<glm::vec4> out;
  out.reserve(scene.normals.size());
  for (const glm::vec3& n : scene.normals) out.push_back(glm::vec4(n, 0.0f));
  return out;
}

std::vector<glm::vec4> per_primitive_texcoords(const Scene& scene) {
  std::vector<glm::vec4> out;
  out.reserve(scene.texcoords.size() / 3 * 2);
  for (size_t i = 0; i + 2 < scene.texcoords.size(); i += 3) {
    const glm::vec2* t = &scene.texcoords[i];
    out.push_back(glm::vec4(t[0], t[1]));
    out.push_back(glm::vec4(t[2], 0.0f, 0.0f));
  }
  return out;
}

}  // namespace

gpu::GpuTexture texture_record(const Texture& t, uint32_t first_texel) {
  return {first_texel, t.width, t.height, uint32_t(t.wrap_s) | uint32_t(t.wrap_t) << 16};
}

uint32_t packed_texel(const Texture& t, size_t i) {
  const uint8_t* p = &t.rgba8[4 * i];
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

GpuShading upload_shading(Context& context, const Scene& scene) {
  // Textures are used only where the mesh has texture coordinates.
  bool textured = !scene.texcoords.empty() && !scene.textures.empty();
  std::vector<gpu::GpuMaterial> materials;
  for (const Material& m : scene.materials)
    materials.push_back({m.base_color, textured ? m.base_color_texture.texture : -1, 0, 0, 0});
  if (materials.empty()) materials.push_back({glm::vec4(1.0f), -1, 0, 0, 0});
  GpuShading out;
  out.material_ids = make_storage_buffer(context, std::span<const uint32_t>(scene.material_ids));
  out.materials = make_storage_buffer(context, std::span<const gpu::GpuMaterial>(materials));
  if (!scene.normals.empty()) {
    std::vector<glm::vec4> normals = per_primitive_normals(scene);
    out.normals = make_storage_buffer(context, std::span<const glm::vec4>(normals));
  }
  if (textured) {
    std::vector<gpu::GpuTexture> textures;
    std::vector<uint32_t> texels;
    for (const Texture& t : scene.textures) {
      CHECK(t.rgba8.size() == size_t(t.width) * t.height * 4 && t.width > 0 && t.height > 0);
      if (texels.size() + size_t(t.width) * t.height > UINT32_MAX) throw Error(scene.source + ": textures too large");
      textures.push_back(texture_record(t, uint32_t(texels.size())));
      for (size_t i = 0; i < size_t(t.width) * t.height; ++i) texels.push_back(packed_texel(t, i));
    }
    uint64_t texel_bytes = uint64_t(texels.size()) * 4, limit = context.info().max_storage_buffer_range;
    if (texel_bytes > limit)
      throw Error(scene.source + ": its textures need " + std::to_string(texel_bytes) +
                  " bytes, more than the device's maxStorageBufferRange of " + std::to_string(limit));
    std::vector<glm::vec4> texcoords = per_primitive_texcoords(scene);
    out.texcoords = make_storage_buffer(context, std::span<const glm::vec4>(texcoords));
    out.textures = make_storage_buffer(context, std::span<const gpu::GpuTexture>(textures));
    out.texels = make_storage_buffer(context, std::span<const uint32_t>(texels));
  }
  return out;
}

// --- Work split ----------------------------------------------------------------

uint64_t rays_per_sample(const gpu::RenderParams& p) {
  if (p.view_mode != gpu::VIEW_SHADED) return 1;
  return 1 + (p.shadows ? 1 : 0) + p.ao_samples;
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
uint64_t RenderOutput::nodes_visited() const { return uint64_t(stats.nodes_hi) << 32 | stats.nodes_lo; }
uint64_t RenderOutput::tris_tested() const { return uint64_t(stats.tris_hi) << 32 | stats.tris_lo; }

RenderPass::RenderPass(Context& context) : context_(context), variants_(8) {}
RenderPass::~RenderPass() = default;

ComputePipeline& RenderPass::pipeline(size_t shading_variant, bool track_depth) {
  size_t variant = shading_variant + (track_depth ? 4 : 0);
  if (!variants_[variant]) {
    bool normals = shading_variant & 1, textures = shading_variant & 2;
    std::vector<VkDescriptorType> types(gpu::RENDER_BASE_BINDINGS + (normals ? 1 : 0) + (textures ? 3 : 0),
                                        VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    for (uint32_t b : {gpu::RENDER_BINDING_ACCUM, gpu::RENDER_BINDING_AOV_HIT, gpu::RENDER_BINDING_AOV_NORMAL})
      types[b] = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    static const std::span<const uint32_t> spirv[4] = {render_spv, render_normals_spv, render_textured_spv,
                                                       render_textured_normals_spv};
    SpecializationConstant track{gpu::RENDER_SPEC_TRACK_DEPTH, track_depth ? 1u : 0u};
    variants_[variant] = std::make_unique<ComputePipeline>(context_, spirv[shading_variant], std::move(types),
                                                           sizeof(gpu::RenderPush),
                                                           std::span<const SpecializationConstant>(&track, 1));
  }
  return *variants_[variant];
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
}

RenderBinding RenderPass::bind(const GpuBvh& bvh, const GpuShading& shading, const RenderTarget& target) {
  RenderBinding b;
  b.shading_variant_ = (shading.has_normals() ? 1 : 0) + (shading.has_textures() ? 2 : 0);
  b.target_ = &target;
  b.params_ = Buffer(context_, sizeof(gpu::RenderParams), STORAGE_USAGE, MemoryKind::DeviceLocal);
  context_.name_object(uint64_t(b.params_.get()), VK_OBJECT_TYPE_BUFFER, "render params");
  std::vector<Binding> bindings = {&bvh.nodes,        &bvh.triangles,       &shading.material_ids,
                                   &shading.materials, &target.accum(),      &target.aov_hit(),
                                   &target.aov_normal(), &target.stats(),    &b.params_};
  if (shading.normals) bindings.emplace_back(&*shading.normals);
  if (shading.textures)
    bindings.insert(bindings.end(), {Binding(&*shading.texcoords), Binding(&*shading.textures),
                                     Binding(&*shading.texels)});
  b.set_ = pipeline(b.shading_variant_, false).bind(std::span<const Binding>(bindings));
  return b;
}

void RenderPass::record_params(VkCommandBuffer cmd, RenderBinding& binding, const gpu::RenderParams& params) {
  check_render_params(params);
  CHECK_MSG(params.width <= binding.target().width() && params.height <= binding.target().height(),
            "render parameters for a larger image than the target");
  CHECK_MSG(!params.write_aov || binding.target().has_aovs(), "AOVs asked of a target without AOV images");
  compute_barrier(cmd);  // dispatches reading the old parameters -> the update
  vkCmdUpdateBuffer(cmd, binding.params_.get(), 0, sizeof params, &params);
  compute_barrier(cmd);  // the update -> the dispatches
  binding.view_mode_ = params.view_mode;
}

void RenderPass::record(VkCommandBuffer cmd, const RenderBinding& binding, const gpu::RenderPush& push) {
  // The set was allocated with the layout of the non-tracking variant; the
  // tracking variant's layout is defined identically, hence compatible.
  const ComputePipeline& p = pipeline(binding.shading_variant_, binding.view_mode_ == gpu::VIEW_BVH_DEPTH);
  compute_barrier(cmd);  // the previous dispatch's sums
  p.dispatch(cmd, binding.set_, &push, push.tile_pixels, gpu::RENDER_WORKGROUP_SIZE);
}

RenderOutput RenderPass::render(const GpuBvh& bvh, const GpuShading& shading, const gpu::RenderParams& params,
                                uint64_t budget, const std::function<void(const RenderProgress&)>& progress,
                                const gpu::DisplayPush* display) {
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
  for (size_t first = 0; first < pixels; first += tile_pixels) {
    uint32_t invocations = uint32_t(std::min(tile_pixels, pixels - first));
    for (uint32_t s0 = 0; s0 < params.spp; s0 += plan.samples_per_pass) {
      gpu::RenderPush push{uint32_t(first), invocations, s0, std::min(plan.samples_per_pass, params.spp - s0)};
      context_.submit_and_wait([&](VkCommandBuffer cmd) {
        timer.reset(cmd);
        record(cmd, binding, push);
        timer.mark(cmd, "render");
      });
      out.gpu_ms += timer.total_ms();
      out.dispatches++;
      state.samples_done += uint64_t(invocations) * push.sample_count;
      state.rays_done = state.samples_done * rays_per_sample(params);
      state.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (progress) progress(state);
    }
  }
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
