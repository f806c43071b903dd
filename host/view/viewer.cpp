#include "view/viewer.hpp"

#include <algorithm>
#include <cstdio>

#include <malloc.h>

#include "render/camera_setup.hpp"
#include "scene/load_scene.hpp"
#include "util/resident_memory.hpp"
#include "view/camera_input.hpp"
#include "view/viewer_impl.hpp"
#include "vk/vk_check.hpp"

namespace vkrt::view {

namespace {

ContextOptions windowed(const ContextOptions& base, const Window& window) {
  ContextOptions o = base;
  o.instance_extensions = window.vulkan_instance_extensions();
  o.create_surface = [&window](VkInstance instance) { return window.create_surface(instance); };
  return o;
}

// The swapchain exists before the overlay, which needs its image count.
Swapchain& made(Swapchain& swapchain, VkExtent2D extent) {
  swapchain.recreate(extent);  // a minimised start gives none yet: frame() retries
  return swapchain;
}

UniqueHandle<VkCommandPool> make_command_pool(Context& context) {
  VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  info.queueFamilyIndex = context.queue_family();
  VkCommandPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateCommandPool(context.device(), &info, nullptr, &pool));
  VkDevice device = context.device();
  return UniqueHandle<VkCommandPool>(pool, [device](VkCommandPool p) { vkDestroyCommandPool(device, p, nullptr); });
}

}  // namespace

Viewer::Viewer(const ViewerOptions& options)
    : options_(options),
      window_(options.width, options.height, "vkrt view"),
      context_(windowed(options.context, window_)),
      kernel_cache_(kernel_cache(context_)),
      swapchain_(context_, options.present_mode),
      overlay_(context_, window_, made(swapchain_, window_.framebuffer_extent())),
      render_pass_(context_),
      display_pass_(context_),
      lbvh_(context_),
      command_pool_(make_command_pool(context_)),
      rig_(Camera{}, Bounds{}),
      budget_(options.target_frame_ms) {
  for (uint32_t i = 0; i < FRAMES_IN_FLIGHT; ++i)
    slots_.push_back(std::make_unique<FrameSlot>(context_, command_pool_.get(), i));
  // A playing animation allocates and frees memory every frame (command
  // buffers, descriptor sets, the driver's own): under glibc's dynamic mmap
  // threshold the freed blocks stay in the heap, fragmented, and the
  // resident memory creeps up over thousands of frames (1.017x over 10,000
  // frames without this, 1.000x with it); a fixed threshold returns large
  // ones to the system (docs/viewer-benchmarks.md, "Playback memory").
  mallopt(M_MMAP_THRESHOLD, 256 * 1024);
  // A scripted run's frame log is made whole, and its pages touched, now:
  // growing it as frames finish would move the process's memory
  // (resident_mib) by the log's own doublings, and filling reserved pages
  // by its 184 bytes per frame. Up to 100,000 frames (17.5 MiB); a longer
  // run's log grows as it goes.
  if (options.frames) {
    log_.resize(std::min<uint32_t>(options.frames, 100000));
    log_.clear();
  }
  controls_.builder = options.builder;
  controls_.render = options.settings;
  controls_.tone = options.tone;
  controls_.spp_per_frame = options.spp_per_frame;
  controls_.overlay_visible = options.overlay;

  // The first scene loads here, in the foreground: there is nothing to show before it.
  Clock::time_point t = Clock::now();
  PreparedScene first = prepare_scene(options.scene, options.builder, options.load);
  // Its render kernels compile in the background while its BVH is built.
  first.shading = std::make_shared<const GpuShading>(
      upload_shading(context_, *first.scene, options.settings, traces_two_levels(*first.scene)));
  if (!options.wait_for_kernels) start_kernel_compiles(*first.shading);
  install_scene(std::move(first));
  say("loaded " + scene_.scene->source + ": " + std::to_string(drawn_triangles(*scene_.scene)) + " triangles, " +
      builder_name(scene_.builder) + " BVH in " + std::to_string(int(scene_.bvh.host_ms)) + " ms (" +
      std::to_string(int(ms_between(t, Clock::now()))) + " ms with loading) on " + context_.info().name +
      (scene_.two ? "; " + scene_.readout.levels : ""));
  say_scene_notes();
  window_.set_title("vkrt view - " + scene_stem(scene_.scene->source));
}

void Viewer::start_kernel_compiles(const GpuShading& shading) {
  const gpu::RenderParams p = make_render_params(Camera{}, controls_.render, Bounds{}, 0, shading.lighting);
  if ((shading.features & FAST_FEATURES) != shading.features)
    render_pass_.ready(options_.layout, shading.features & FAST_FEATURES, p);
  render_pass_.ready(options_.layout, shading.features, p);
}

Viewer::~Viewer() {
  vkDeviceWaitIdle(context_.device());
  if (job_.busy()) say("waiting for the background " + job_.what() + " to finish");
}

void Viewer::say(const std::string& line) const {
  if (!options_.quiet) std::fprintf(stderr, "vkrt view: %s\n", line.c_str());
}

void Viewer::say_scene_notes() const {
  for (const std::string& w : scene_.scene->warnings) say("warning: " + w);
  for (const std::string& f : scene_.scene->ignored_features)
    if (!scene_.animated || f.find(": not played; ") == std::string::npos) say("note: " + f);  // it plays
  say(scene_.shading->lighting.summary);
}

void Viewer::run() {
  last_frame_end_ = Clock::now();
  while (!quit_ && !window_.should_close() && (options_.frames == 0 || frame_index_ < options_.frames)) {
    if (!frame()) break;
  }
  VK_CHECK(vkDeviceWaitIdle(context_.device()));
  for (auto& slot : slots_) {
    FrameRecord r;
    if (slot->finish(r)) log_finished(r);
  }
  // Frames are logged as they finish; minimised ones at once.
  std::stable_sort(log_.begin(), log_.end(), [](const FrameRecord& a, const FrameRecord& b) { return a.frame < b.frame; });
  if (!options_.screenshot.empty()) write_screenshot(options_.screenshot);
  FrameSummary all = summarize_frames(log_, options_.warmup_frames);
  char line[256];
  std::snprintf(line, sizeof line,
                "%u frames (%u after %u warm-up): median %.1f ms (%.1f fps), p95 %.1f ms, %.2f Mrays/s; "
                "first image after %.0f ms",
                frame_index_, all.frames, options_.warmup_frames, all.ms.median, all.fps, all.ms.p95,
                all.mrays.median, first_image_ms_);
  say(line);
  if (!options_.json.empty()) write_json();
}

void Viewer::skip_frame(bool minimised) {
  FrameRecord r;
  r.frame = frame_index_++;
  r.rendered = false;
  Clock::time_point now = Clock::now();
  r.ms = ms_between(last_frame_end_, now);
  last_frame_end_ = now;
  log_.push_back(r);
  if (minimised) window_.wait_events(0.05);  // no busy loop while nothing can be shown
}

// A swapchain for the window as it is now; false while minimised (0 x 0).
bool Viewer::ensure_swapchain() {
  VkExtent2D extent = window_.framebuffer_extent();
  if (extent.width == 0 || extent.height == 0) return false;
  VkExtent2D made = swapchain_.made_for();
  if (!swapchain_.valid() || extent.width != made.width || extent.height != made.height) {
    if (!swapchain_.recreate(extent)) return false;
    overlay_.swapchain_recreated(swapchain_);
  }
  VkExtent2D size = swapchain_.extent();
  if (!full_ || full_->width() != size.width || full_->height() != size.height) recreate_targets(size);
  return true;
}

bool Viewer::frame() {
  window_.poll_events();
  run_script_actions();
  if (quit_ || window_.should_close()) return false;
  FrameInput input = window_.take_input();
  poll_jobs();
  for (const std::string& path : input.dropped_files) request_load(path);
  if (!ensure_swapchain()) {
    skip_frame(true);
    return true;
  }

  FrameSlot& slot = *slots_[frame_index_ % FRAMES_IN_FLIGHT];
  FrameRecord finished;
  if (slot.finish(finished)) log_finished(finished);
  uint32_t image = 0;
  Clock::time_point acquire_start = Clock::now();
  VkResult acquired = vkAcquireNextImageKHR(context_.device(), swapchain_.get(), uint64_t(10) * 1000000000ull,
                                            slot.image_available(), VK_NULL_HANDLE, &image);
  double acquire_ms = ms_between(acquire_start, Clock::now());
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {  // nothing was signalled: recreate next frame
    swapchain_.recreate({0, 0});
    skip_frame(false);
    return true;
  }
  if (acquired == VK_TIMEOUT) throw Error("the window's swapchain gave no image within 10 s");
  if (acquired != VK_SUBOPTIMAL_KHR) VK_CHECK(acquired);

  // The overlay first: its controls apply to this frame.
  Clock::time_point overlay_start = Clock::now();
  ViewerControls before = controls_;
  PanelRequests requests;
  overlay_.begin_frame();
  if (controls_.overlay_visible) requests = draw_panel(controls_, readout());
  overlay_.end_frame();
  double overlay_cpu_ms = ms_between(overlay_start, Clock::now());
  apply_controls(before);
  handle_panel(requests);
  handle_keys(input);
  if (quit_) return false;

  double frame_seconds = last_measured_.ms > 0 ? last_measured_.ms / 1e3 : 1.0 / 30.0;
  if (!path_)
    apply_camera_input(rig_, input, window_, swapchain_.extent(), frame_seconds, !overlay_.wants_mouse(),
                       !overlay_.wants_keyboard());
  else  // a scripted run follows the path once; an interactive one loops it every 240 frames
    path_camera_ = options_.frames ? path_->frame(frame_index_, options_.frames, rig_.camera())
                                   : path_->frame(frame_index_ % 240, 240, rig_.camera());
  bool camera_changed = rig_.version() != camera_version_ ||
                        (path_ && (camera().position != last_camera_.position || camera().forward != last_camera_.forward));
  Clock::time_point now = Clock::now();
  if (camera_changed) {
    camera_version_ = rig_.version();
    last_camera_ = camera();
    last_move_ = now;
    user_moved_ = true;
    restart();
  }
  // A playing animation changes the image every frame, as a moving camera
  // does: the frame-time budget's preview, until it pauses.
  bool moving = (user_moved_ && ms_between(last_move_, now) < MOVING_HOLD_MS) ||
                (scene_.animated && controls_.playing);

  FrameRecord rec;
  rec.frame = frame_index_;
  rec.rendered = true;
  rec.overlay_cpu_ms = overlay_cpu_ms;
  rec.view_mode = controls_.render.view_mode;
  rec.epoch = epoch_;
  rec.resident_bytes = resident_bytes();
  advance_animation(rec);
  slot.begin(rec);
  record_frame(slot, image, moving);
  VK_CHECK(vkEndCommandBuffer(slot.cmd()));
  const bool compiling = slot.record().compiling;
  submit_and_present(slot, image, acquired, acquire_ms);
  // Nothing rendered while the kernels compile: no busy loop that takes the
  // compiles' cores; input still wakes the window at once.
  if (compiling) window_.wait_events(0.02);
  return true;
}

void Viewer::submit_and_present(FrameSlot& slot, uint32_t image, VkResult acquired, double acquire_ms) {
  Clock::time_point submit_start = Clock::now();
  VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;  // the blit into the image
  VkSemaphore finished = swapchain_.render_finished(image);
  VkSemaphore available = slot.image_available();
  VkCommandBuffer cmd = slot.cmd();
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &available;
  submit.pWaitDstStageMask = &wait_stage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &finished;
  VK_CHECK(vkQueueSubmit(context_.queue(), 1, &submit, slot.fence()));
  VkSwapchainKHR swapchain = swapchain_.get();
  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &finished;
  present.swapchainCount = 1;
  present.pSwapchains = &swapchain;
  present.pImageIndices = &image;
  VkResult presented = vkQueuePresentKHR(context_.queue(), &present);
  Clock::time_point end = Clock::now();
  // Out of date or suboptimal: made again for the window next frame.
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR || acquired == VK_SUBOPTIMAL_KHR)
    swapchain_.recreate({0, 0});
  else
    VK_CHECK(presented);
  if (!window_shot_path_.empty()) write_window_screenshot();
  if (first_image_ms_ < 0 && !slot.record().compiling) {
    VK_CHECK(vkQueueWaitIdle(context_.queue()));
    first_image_ms_ = ms_between(options_.start, Clock::now());
    say("first image after " + std::to_string(int(first_image_ms_)) + " ms");
  }
  slot.record().present_ms = acquire_ms + ms_between(submit_start, end);
  slot.record().ms = ms_between(last_frame_end_, end);
  last_frame_end_ = end;
  frame_index_++;
}

void run_viewer(const ViewerOptions& options) {
  Viewer viewer(options);
  viewer.run();
}

}  // namespace vkrt::view
