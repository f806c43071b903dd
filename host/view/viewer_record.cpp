// What a frame records: the render (the moving camera's preview, or the
// next samples of the still image), the display pass, the blit into the
// swapchain image, the overlay and the counters' copy; the render targets
// and parameters they use; what a finished frame's measurements change.
#include <algorithm>
#include <cmath>

#include "render/camera_setup.hpp"
#include "view/viewer_impl.hpp"
#include "vk/vk_check.hpp"

namespace vkrt::view {

namespace {

// The farthest point of the bounds along the view direction.
float far_distance(const Camera& c, const Bounds& b) {
  if (b.empty()) return 1.0f;
  float far = 0.0f;
  for (int i = 0; i < 8; ++i) {
    glm::vec3 corner((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
    far = std::max(far, glm::dot(corner - c.position, c.forward));
  }
  return far > 0.0f ? far : 1.0f;
}

}  // namespace

void Viewer::recreate_targets(VkExtent2D extent) {
  VK_CHECK(vkDeviceWaitIdle(context_.device()));
  full_binding_.reset();
  preview_binding_.reset();
  fast_full_binding_.reset();
  fast_preview_binding_.reset();
  full_display_ = {};
  preview_display_ = {};
  full_.emplace(context_, extent.width, extent.height, false, "view");
  preview_.emplace(context_, extent.width, extent.height, false, "preview");
  full_display_ = display_pass_.bind(*full_);
  preview_display_ = display_pass_.bind(*preview_);
  rebind();
  shown_ = {};
  reconfigure();  // another size costs differently
}

void Viewer::rebind() {
  const GpuAccel& accel = scene_.accel();
  full_binding_ = render_pass_.bind(accel, *scene_.shading, *full_);
  preview_binding_ = render_pass_.bind(accel, *scene_.shading, *preview_);
  fast_full_binding_ = render_pass_.bind(accel, *scene_.shading, *full_, FAST_FEATURES);
  fast_preview_binding_ = render_pass_.bind(accel, *scene_.shading, *preview_, FAST_FEATURES);
}

Viewer::KernelSet Viewer::choose_kernels() {
  if (options_.wait_for_kernels) return KernelSet::Scene;  // record() waits for them
  const gpu::RenderParams p = params_for(full_->width(), full_->height());
  const GpuAccel& accel = scene_.accel();
  if (render_pass_.ready(accel, *scene_.shading, p)) return KernelSet::Scene;
  if ((scene_.shading->features & FAST_FEATURES) != scene_.shading->features &&
      render_pass_.ready(accel, *scene_.shading, p, FAST_FEATURES))
    return KernelSet::Fast;
  return KernelSet::None;
}

RenderBinding& Viewer::binding_for(bool preview) {
  if (kernels_ == KernelSet::Fast) return preview ? *fast_preview_binding_ : *fast_full_binding_;
  return preview ? *preview_binding_ : *full_binding_;
}

gpu::RenderParams Viewer::params_for(uint32_t width, uint32_t height) const {
  RenderSettings s = controls_.render;
  s.width = width;
  s.height = height;
  s.aovs = false;
  return make_render_params(camera(), s, scene_.bounds, scene_.accel().node_count, scene_.shading->lighting);
}

gpu::DisplayPush Viewer::display_push() const {
  gpu::DisplayPush p = tone_map_push(controls_.tone);
  p.mode = display_mode(controls_.render.view_mode);
  glm::vec3 bg = controls_.render.light.background;  // linear; the scalar views blend in display space
  p.miss_colour = glm::vec4(glm::vec3(linear_to_srgb8(bg.x), linear_to_srgb8(bg.y), linear_to_srgb8(bg.z)) / 255.0f,
                            1.0f);
  float range = controls_.scalar_range;
  if (range <= 0) {
    if (controls_.render.view_mode == gpu::VIEW_DEPTH) range = far_distance(camera(), scene_.bounds);
    // BvhMetrics::max_depth counts the leaf level too; the view shows the
    // depth of the node that holds the leaf, at most one less.
    else if (controls_.render.view_mode == gpu::VIEW_BVH_DEPTH)
      range = scene_.readout.metrics_ready ? float(std::max(scene_.readout.max_depth, 2u) - 1) : float(gpu::BVH_MAX_DEPTH);
    else range = auto_heat_range_ > 0 ? auto_heat_range_ : 64.0f;
  }
  p.range_max = std::max(range, 1e-6f);
  return p;
}

// Records the render (preview or refinement), the display pass, the blit
// into swapchain image `image`, the overlay and the counters' copy.
void Viewer::record_frame(FrameSlot& slot, uint32_t image, bool moving) {
  VkCommandBuffer cmd = slot.cmd();
  FrameRecord& rec = slot.record();
  slot.timer().reset(cmd);
  bool auto_budget = controls_.spp_per_frame == 0;
  const RenderTarget* rendered = nullptr;
  const KernelSet kernels = choose_kernels();
  if (kernels != KernelSet::None && kernels != kernels_) {  // another set renders another image: start over
    kernels_ = kernels;
    reconfigure();
  }
  rec.fast_kernels = kernels == KernelSet::Fast;
  if (kernels == KernelSet::None) {  // compiling: the last image stays up
    rec.compiling = true;
    if (!shown_.target) shown_ = {&*full_, full_->width(), full_->height(), 0};
    rendered = shown_.target;
  } else if (moving || (restart_ && !preview_valid_ && auto_budget)) {
    record_preview(cmd, rec);
    rendered = &*preview_;
    shown_ = {&*preview_, preview_w_, preview_h_, 1};
  } else {
    record_refinement(cmd, rec);
    rendered = &*full_;
    // Until every pixel has a sample, the preview of this camera stays up.
    bool partial = schedule_.completed_spp() == 0;
    if (!partial || !preview_valid_) shown_ = {&*full_, full_->width(), full_->height(), schedule_.completed_spp()};
  }
  slot.timer().mark(cmd, "render");

  const DescriptorSet& set = shown_.target == &*preview_ ? preview_display_ : full_display_;
  display_pass_.record(cmd, *shown_.target, set, display_push(), {shown_.width, shown_.height});
  slot.timer().mark(cmd, "display");

  // Blit the shown image (the preview's corner, scaled) into the swapchain
  // image. The acquire semaphore waits at TRANSFER, which this barrier's
  // source stage chains with.
  VkImage dst = swapchain_.image(image);
  image_barrier(cmd, dst, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
  VkExtent2D out = swapchain_.extent();
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {int32_t(shown_.width), int32_t(shown_.height), 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstOffsets[1] = {int32_t(out.width), int32_t(out.height), 1};
  bool scaled = shown_.width != out.width || shown_.height != out.height;
  vkCmdBlitImage(cmd, shown_.target->display().get(), VK_IMAGE_LAYOUT_GENERAL, dst,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, scaled ? VK_FILTER_LINEAR : VK_FILTER_NEAREST);
  slot.timer().mark(cmd, "copy");
  overlay_.record(cmd, swapchain_, image, controls_.overlay_visible);
  slot.timer().mark(cmd, "overlay");
  if (!window_shot_path_.empty()) record_window_copy(cmd, image);

  // The render's counters, for Mrays/s once the frame finished.
  compute_barrier(cmd);
  VkBufferCopy region{0, 0, sizeof(gpu::RenderStats)};
  vkCmdCopyBuffer(cmd, rendered->stats().get(), slot.stats_copy().get(), 1, &region);
  host_read_barrier(cmd);
  rec.spp = shown_.spp;
}

// A moving camera: one sample per pixel at the budget's scale, into the
// preview target's top-left corner.
void Viewer::record_preview(VkCommandBuffer cmd, FrameRecord& rec) {
  uint64_t full_pixels = uint64_t(full_->width()) * full_->height();
  float scale = budget_.preview_scale(full_pixels);
  preview_w_ = std::max(1u, uint32_t(std::lround(full_->width() * scale)));
  preview_h_ = std::max(1u, uint32_t(std::lround(full_->height() * scale)));
  gpu::RenderParams params = params_for(preview_w_, preview_h_);
  preview_->record_clear_stats(cmd);
  RenderBinding& binding = binding_for(true);
  render_pass_.record_params(cmd, binding, params);
  ProgressiveSchedule one;
  one.reset(preview_w_ * preview_h_, 1, 1, controls_.render.paths_in_flight);
  for (const gpu::RenderTile& push : one.next(uint64_t(preview_w_) * preview_h_)) render_pass_.record(cmd, binding, push);
  rec.moving = true;
  rec.pixel_samples = uint64_t(preview_w_) * preview_h_;
  rec.width = preview_w_;
  rec.height = preview_h_;
  preview_valid_ = true;
}

// A still camera: the next samples of the full-size accumulation.
void Viewer::record_refinement(VkCommandBuffer cmd, FrameRecord& rec) {
  uint32_t pixels = full_->width() * full_->height();
  gpu::RenderParams params = params_for(full_->width(), full_->height());
  if (restart_) {
    schedule_.reset(pixels, params.spp, 1, controls_.render.paths_in_flight);
    restart_ = false;
  }
  full_->record_clear_stats(cmd);
  RenderBinding& binding = binding_for(false);
  render_pass_.record_params(cmd, binding, params);
  uint64_t budget = controls_.spp_per_frame ? uint64_t(controls_.spp_per_frame) * pixels : budget_.still_pixel_samples();
  uint64_t before = schedule_.pixel_samples_done();
  if (!schedule_.done())
    for (const gpu::RenderTile& push : schedule_.next(budget)) render_pass_.record(cmd, binding, push);
  rec.pixel_samples = schedule_.pixel_samples_done() - before;
  rec.width = full_->width();
  rec.height = full_->height();
}

void Viewer::log_finished(const FrameRecord& r) {
  log_.push_back(r);
  last_measured_ = r;
  if (r.epoch != epoch_) return;  // it measured a scene, BVH or settings no longer shown
  if (r.pixel_samples > 0) budget_.record(r.pixel_samples, r.render_ms, std::max(0.0, r.ms - r.render_ms));
  // The heat views' colour scale: the most any camera ray of the first
  // measured frame of this view needed (set once, so that the legend holds
  // while samples accumulate).
  bool heat = r.view_mode == gpu::VIEW_HEAT_NODES || r.view_mode == gpu::VIEW_HEAT_TRIANGLES;
  if (heat && heat_range_mode_ != r.view_mode && r.max_count > 0) {
    auto_heat_range_ = float(r.max_count);
    heat_range_mode_ = r.view_mode;
  }
}

}  // namespace vkrt::view
