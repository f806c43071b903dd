#include "view/viewer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "gpu/display_pass.hpp"
#include "gpu/render_pass.hpp"
#include "interactive/frame_log.hpp"
#include "interactive/view_script.hpp"
#include "render/camera_path.hpp"
#include "render/camera_rig.hpp"
#include "render/camera_setup.hpp"
#include "render/frame_budget.hpp"
#include "render/progressive.hpp"
#include "view/camera_input.hpp"
#include "view/frame_slot.hpp"
#include "view/overlay.hpp"
#include "view/overlay_panel.hpp"
#include "view/swapchain.hpp"
#include "view/viewer_scene.hpp"
#include "view/window.hpp"
#include "vk/vk_check.hpp"

namespace vkrt::view {

namespace {

using Clock = std::chrono::steady_clock;
constexpr uint32_t FRAMES_IN_FLIGHT = 2;
// A camera that moved within this time still counts as moving (mouse
// events do not arrive every frame).
constexpr double MOVING_HOLD_MS = 150.0;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// The display pass's mode for a view mode.
uint32_t display_mode(uint32_t view_mode) {
  switch (view_mode) {
    case gpu::VIEW_SHADED: return gpu::DISPLAY_TONE_MAPPED;
    case gpu::VIEW_DEPTH:
    case gpu::VIEW_BVH_DEPTH: return gpu::DISPLAY_SCALAR_HITS;
    case gpu::VIEW_HEAT_NODES:
    case gpu::VIEW_HEAT_TRIANGLES: return gpu::DISPLAY_SCALAR;
    default: return gpu::DISPLAY_COLOUR;
  }
}

std::string scalar_unit(uint32_t view_mode) {
  switch (view_mode) {
    case gpu::VIEW_DEPTH: return "hit distance (scene units)";
    case gpu::VIEW_BVH_DEPTH: return "BVH depth of the hit (root = 1)";
    case gpu::VIEW_HEAT_NODES: return "nodes visited per camera ray";
    case gpu::VIEW_HEAT_TRIANGLES: return "triangles tested per camera ray";
    default: return "";
  }
}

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

std::string scene_stem(const std::string& source) {
  std::string stem = std::filesystem::path(source).stem().string();
  return stem.empty() ? "scene" : stem;
}

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& options);
  ~Viewer();
  void run();

 private:
  struct ShownImage {  // what the last frame showed
    const RenderTarget* target = nullptr;
    uint32_t width = 0, height = 0;
    uint32_t spp = 0;
  };

  bool frame();
  void skip_frame(bool minimised);
  void run_script_actions();
  void apply_action(const ViewAction& a);
  void handle_keys(const FrameInput& input);
  void apply_controls(const ViewerControls& before);
  void poll_jobs();
  void request_build(BuilderKind builder);
  void request_load(const std::string& path);
  void install_scene(PreparedScene prepared);
  void recreate_targets(VkExtent2D extent);
  void rebind();
  void restart() { restart_ = true; preview_valid_ = false; }
  // A new configuration (scene, BVH, render settings): its cost is unknown.
  void reconfigure() {
    restart();
    budget_.reset();
  }
  gpu::RenderParams params_for(uint32_t width, uint32_t height) const;
  gpu::DisplayPush display_push(const Camera& camera) const;
  void record_frame(FrameSlot& slot, uint32_t image, bool moving);
  uint32_t record_preview(VkCommandBuffer cmd, FrameRecord& rec);
  void record_refinement(VkCommandBuffer cmd, FrameRecord& rec);
  void log_finished(const FrameRecord& r);
  void write_screenshot(const std::string& path);
  void record_window_copy(VkCommandBuffer cmd, uint32_t image);
  void write_window_screenshot();
  ViewerReadout readout() const;
  void write_json() const;
  void say(const std::string& line) const;

  ViewerOptions options_;
  Window window_;
  Context context_;
  Swapchain swapchain_;
  Overlay overlay_;
  RenderPass render_pass_;
  DisplayPass display_pass_;
  LbvhBuilder lbvh_;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  std::vector<std::unique_ptr<FrameSlot>> slots_;

  ViewerScene scene_;
  uint64_t generation_ = 0;
  SceneJob job_;
  std::function<void()> queued_job_;
  std::string job_kind_;                 // "builder" or "load"
  Clock::time_point job_requested_;
  MetricsJob metrics_;

  std::optional<RenderTarget> full_, preview_;
  std::optional<RenderBinding> full_binding_, preview_binding_;
  DescriptorSet full_display_, preview_display_;

  CameraRig rig_;
  std::optional<CameraPath> path_;
  Camera path_camera_;
  uint64_t camera_version_ = 0;          // the rig version the accumulation is of
  Camera last_camera_{};
  bool user_moved_ = false;
  Clock::time_point last_move_{};

  ViewerControls controls_;
  ProgressiveSchedule schedule_;
  FrameBudget budget_;
  bool restart_ = true;
  bool preview_valid_ = false;
  uint32_t preview_w_ = 0, preview_h_ = 0;
  ShownImage shown_;
  float auto_heat_range_ = 0;            // measured, per scene, builder and view mode
  uint32_t heat_range_mode_ = UINT32_MAX;

  std::vector<ViewAction> script_;
  size_t next_action_ = 0;
  uint32_t frame_index_ = 0;
  std::vector<FrameRecord> log_;
  FrameRecord last_measured_;
  Clock::time_point last_frame_end_ = Clock::now();
  double first_image_ms_ = -1;
  nlohmann::json events_ = nlohmann::json::array();
  std::string message_;
  bool quit_ = false;
  std::string window_shot_path_;           // a window screenshot asked for this frame
  std::optional<Buffer> window_shot_;      // its copy of the swapchain image
};

ContextOptions windowed(const ContextOptions& base, const Window& window) {
  ContextOptions o = base;
  o.instance_extensions = window.vulkan_instance_extensions();
  o.create_surface = [&window](VkInstance instance) { return window.create_surface(instance); };
  return o;
}

Viewer::Viewer(const ViewerOptions& options)
    : options_(options),
      window_(options.width, options.height, "vkrt view"),
      context_(windowed(options.context, window_)),
      swapchain_(context_, options.present_mode),
      overlay_(context_, window_, [&]() -> Swapchain& {
        swapchain_.recreate(window_.framebuffer_extent());
        return swapchain_;
      }()),
      render_pass_(context_),
      display_pass_(context_),
      lbvh_(context_),
      rig_(Camera{}, Bounds{}),
      budget_(options.target_frame_ms) {
  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = context_.queue_family();
  VK_CHECK(vkCreateCommandPool(context_.device(), &pool, nullptr, &command_pool_));
  for (uint32_t i = 0; i < FRAMES_IN_FLIGHT; ++i)
    slots_.push_back(std::make_unique<FrameSlot>(context_, command_pool_, i));

  controls_.builder = options.builder;
  controls_.render = options.settings;
  controls_.tone = options.tone;
  controls_.spp_per_frame = options.spp_per_frame;
  controls_.overlay_visible = options.overlay;
  if (!options.script.empty()) script_ = load_view_script(options.script);

  // The first scene loads here, in the foreground: there is nothing to show before it.
  Clock::time_point t = Clock::now();
  install_scene(prepare_scene(options.scene, options.builder));
  say("loaded " + scene_.scene->source + ": " + std::to_string(scene_.scene->triangle_count()) + " triangles, " +
      builder_name(scene_.builder) + " BVH in " + std::to_string(int(scene_.bvh.host_ms)) + " ms (" +
      std::to_string(int(ms_between(t, Clock::now()))) + " ms with loading) on " + context_.info().name);
  window_.set_title("vkrt view - " + scene_stem(scene_.scene->source));
}

Viewer::~Viewer() {
  vkDeviceWaitIdle(context_.device());
  slots_.clear();
  vkDestroyCommandPool(context_.device(), command_pool_, nullptr);
}

void Viewer::say(const std::string& line) const {
  if (!options_.quiet) std::fprintf(stderr, "vkrt view: %s\n", line.c_str());
}

// --- Scenes, builds and their jobs ---------------------------------------------

void Viewer::install_scene(PreparedScene prepared) {
  bool new_scene = !scene_.scene || prepared.scene != scene_.scene;
  ViewerScene next = finish_scene(context_, lbvh_, std::move(prepared), scene_, ++generation_);
  VK_CHECK(vkDeviceWaitIdle(context_.device()));  // frames in flight read the old buffers
  full_binding_.reset();
  preview_binding_.reset();
  scene_ = std::move(next);
  if (new_scene) {
    rig_ = CameraRig(scene_camera(*scene_.scene), scene_.bounds);
    if (options_.camera_path == "orbit") path_ = CameraPath::orbit(rig_.camera(), rig_.pivot());
    else if (!options_.camera_path.empty()) path_ = CameraPath::load(options_.camera_path, rig_.camera());
    camera_version_ = rig_.version();
    user_moved_ = false;
  }
  controls_.builder = scene_.builder;
  heat_range_mode_ = UINT32_MAX;
  metrics_.start(context_, scene_);
  if (full_) rebind();
  reconfigure();
}

void Viewer::rebind() {
  full_binding_ = render_pass_.bind(scene_.bvh.gpu, *scene_.shading, *full_);
  preview_binding_ = render_pass_.bind(scene_.bvh.gpu, *scene_.shading, *preview_);
}

void Viewer::request_build(BuilderKind builder) {
  auto scene = scene_.scene;
  auto start = [this, scene, builder] {
    job_kind_ = "builder";
    job_.start("building " + builder_name(builder) + " BVH",
               [scene, builder] { return prepare_build(scene, builder); });
  };
  job_requested_ = Clock::now();
  if (job_.busy()) queued_job_ = start;
  else start();
}

void Viewer::request_load(const std::string& path) {
  BuilderKind builder = controls_.builder;
  auto start = [this, path, builder] {
    job_kind_ = "load";
    job_.start("loading " + path, [path, builder] { return prepare_scene(path, builder); });
  };
  job_requested_ = Clock::now();
  if (job_.busy()) queued_job_ = start;
  else start();
}

void Viewer::poll_jobs() {
  metrics_.poll(scene_);
  if (!job_.busy()) return;
  std::string error;
  std::optional<PreparedScene> done = job_.take(error);
  if (!done && error.empty()) return;  // still running
  std::string kind = job_kind_;
  if (done) {
    try {
      install_scene(std::move(*done));
      double ms = ms_between(job_requested_, Clock::now());
      message_.clear();
      say((kind == "builder" ? "switched to " + builder_name(scene_.builder) : "loaded " + scene_.scene->source) +
          " in " + std::to_string(int(ms)) + " ms");
      events_.push_back({{"frame", frame_index_}, {"event", kind}, {"builder", builder_name(scene_.builder)},
                         {"scene", scene_.scene->source}, {"ms", ms}});
      window_.set_title("vkrt view - " + scene_stem(scene_.scene->source));
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (!error.empty()) {
    message_ = "error: " + error;
    std::fprintf(stderr, "vkrt view: error: %s (keeping %s)\n", error.c_str(), scene_.scene->source.c_str());
    events_.push_back({{"frame", frame_index_}, {"event", kind + "-failed"}, {"error", error}});
    controls_.builder = scene_.builder;
  }
  if (queued_job_) std::exchange(queued_job_, nullptr)();
}

// --- Targets --------------------------------------------------------------------

void Viewer::recreate_targets(VkExtent2D extent) {
  VK_CHECK(vkDeviceWaitIdle(context_.device()));
  full_binding_.reset();
  preview_binding_.reset();
  full_display_ = {};
  preview_display_ = {};
  full_.emplace(context_, extent.width, extent.height, false, "view");
  preview_.emplace(context_, extent.width, extent.height, false, "preview");
  full_display_ = display_pass_.bind(*full_);
  preview_display_ = display_pass_.bind(*preview_);
  rebind();
  shown_ = {};
  restart();
}

gpu::RenderParams Viewer::params_for(uint32_t width, uint32_t height) const {
  RenderSettings s = controls_.render;
  s.width = width;
  s.height = height;
  s.aovs = false;
  return make_render_params(path_ ? path_camera_ : rig_.camera(), s, scene_.bounds, scene_.bvh.gpu.node_count);
}

gpu::DisplayPush Viewer::display_push(const Camera& camera) const {
  gpu::DisplayPush p = tone_map_push(controls_.tone);
  p.mode = display_mode(controls_.render.view_mode);
  glm::vec3 bg = controls_.render.light.background;  // linear; the scalar views blend in display space
  p.miss_colour = glm::vec4(glm::vec3(linear_to_srgb8(bg.x), linear_to_srgb8(bg.y), linear_to_srgb8(bg.z)) / 255.0f,
                            1.0f);
  float range = controls_.scalar_range;
  if (range <= 0) {
    if (controls_.render.view_mode == gpu::VIEW_DEPTH) range = far_distance(camera, scene_.bounds);
    else if (controls_.render.view_mode == gpu::VIEW_BVH_DEPTH)
      range = scene_.readout.metrics_ready ? float(scene_.readout.max_depth) : float(gpu::BVH_MAX_DEPTH);
    else range = auto_heat_range_ > 0 ? auto_heat_range_ : 64.0f;
  }
  p.range_max = std::max(range, 1e-6f);
  return p;
}

// --- One frame ------------------------------------------------------------------

void Viewer::run() {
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

bool Viewer::frame() {
  window_.poll_events();
  run_script_actions();
  if (quit_ || window_.should_close()) return false;
  FrameInput input = window_.take_input();
  poll_jobs();
  for (const std::string& path : input.dropped_files) request_load(path);

  VkExtent2D extent = window_.framebuffer_extent();
  if (extent.width == 0 || extent.height == 0) {
    skip_frame(true);
    return true;
  }
  if (!swapchain_.valid() || extent.width != swapchain_.extent().width ||
      extent.height != swapchain_.extent().height) {
    if (!swapchain_.recreate(extent)) {
      skip_frame(true);
      return true;
    }
    overlay_.swapchain_recreated(swapchain_);
  }
  VkExtent2D size = swapchain_.extent();
  if (!full_ || full_->width() != size.width || full_->height() != size.height) recreate_targets(size);

  FrameSlot& slot = *slots_[frame_index_ % FRAMES_IN_FLIGHT];
  FrameRecord finished;
  if (slot.finish(finished)) log_finished(finished);

  uint32_t image = 0;
  Clock::time_point present_start = Clock::now();
  VkResult acquired = vkAcquireNextImageKHR(context_.device(), swapchain_.get(), uint64_t(10) * 1000000000ull,
                                            slot.image_available(), VK_NULL_HANDLE, &image);
  double acquire_ms = ms_between(present_start, Clock::now());
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
    swapchain_.recreate(window_.framebuffer_extent());
    overlay_.swapchain_recreated(swapchain_);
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
  if (requests.screenshot) input.keys_pressed.push_back(GLFW_KEY_P);
  if (requests.frame_scene) input.keys_pressed.push_back(GLFW_KEY_F);
  if (requests.reset_camera) input.keys_pressed.push_back(GLFW_KEY_R);
  handle_keys(input);
  if (quit_) return false;

  double frame_seconds = last_measured_.ms > 0 ? last_measured_.ms / 1e3 : 1.0 / 30.0;
  if (!path_)
    apply_camera_input(rig_, input, window_, size, scene_.bounds, frame_seconds, !overlay_.wants_mouse(),
                       !overlay_.wants_keyboard());
  else  // a scripted run follows the path once; an interactive one loops it every 240 frames
    path_camera_ = options_.frames ? path_->frame(frame_index_, options_.frames, rig_.camera())
                                   : path_->frame(frame_index_ % 240, 240, rig_.camera());
  const Camera& camera = path_ ? path_camera_ : rig_.camera();
  bool camera_changed = rig_.version() != camera_version_ ||
                        (path_ && (camera.position != last_camera_.position || camera.forward != last_camera_.forward));
  Clock::time_point now = Clock::now();
  if (camera_changed) {
    camera_version_ = rig_.version();
    last_camera_ = camera;
    last_move_ = now;
    user_moved_ = true;
    restart();
  }
  bool moving = user_moved_ && ms_between(last_move_, now) < MOVING_HOLD_MS;

  FrameRecord rec;
  rec.frame = frame_index_;
  rec.rendered = true;
  rec.overlay_cpu_ms = overlay_cpu_ms;
  rec.view_mode = controls_.render.view_mode;
  slot.begin(rec);
  record_frame(slot, image, moving);
  VK_CHECK(vkEndCommandBuffer(slot.cmd()));

  Clock::time_point submit_start = Clock::now();
  VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSemaphore finished_sem = swapchain_.render_finished(image);
  VkSemaphore available = slot.image_available();
  VkCommandBuffer cmd = slot.cmd();
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &available;
  submit.pWaitDstStageMask = &wait_stage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &finished_sem;
  VK_CHECK(vkQueueSubmit(context_.queue(), 1, &submit, slot.fence()));
  VkSwapchainKHR swapchain = swapchain_.get();
  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &finished_sem;
  present.swapchainCount = 1;
  present.pSwapchains = &swapchain;
  present.pImageIndices = &image;
  VkResult presented = vkQueuePresentKHR(context_.queue(), &present);
  Clock::time_point end = Clock::now();
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR || acquired == VK_SUBOPTIMAL_KHR) {
    swapchain_.recreate(window_.framebuffer_extent());
    overlay_.swapchain_recreated(swapchain_);
  } else {
    VK_CHECK(presented);
  }
  if (!window_shot_path_.empty()) write_window_screenshot();
  if (first_image_ms_ < 0) {
    VK_CHECK(vkQueueWaitIdle(context_.queue()));
    first_image_ms_ = ms_between(options_.start, Clock::now());
    say("first image after " + std::to_string(int(first_image_ms_)) + " ms");
  }
  slot.record().present_ms = acquire_ms + ms_between(submit_start, end);
  slot.record().ms = ms_between(last_frame_end_, end);
  last_frame_end_ = end;
  frame_index_++;
  return true;
}

// Records the render (preview or refinement), the display pass, the blit
// into swapchain image `image`, the overlay and the counters' copy.
void Viewer::record_frame(FrameSlot& slot, uint32_t image, bool moving) {
  VkCommandBuffer cmd = slot.cmd();
  FrameRecord& rec = slot.record();
  slot.timer().reset(cmd);
  bool auto_budget = controls_.spp_per_frame == 0;
  const RenderTarget* rendered = nullptr;
  if (moving || (restart_ && !preview_valid_ && auto_budget)) {
    record_preview(cmd, rec);
    rendered = &*preview_;
    shown_ = {&*preview_, preview_w_, preview_h_, 1};
  } else {
    record_refinement(cmd, rec);
    rendered = &*full_;
    bool partial = schedule_.completed_spp() == 0;
    if (!partial || !preview_valid_) shown_ = {&*full_, full_->width(), full_->height(), schedule_.completed_spp()};
  }
  slot.timer().mark(cmd, "render");

  const Camera& camera = path_ ? path_camera_ : rig_.camera();
  gpu::DisplayPush push = display_push(camera);
  const DescriptorSet& set = shown_.target == &*preview_ ? preview_display_ : full_display_;
  display_pass_.record(cmd, *shown_.target, set, push, {shown_.width, shown_.height});
  slot.timer().mark(cmd, "display");

  // Blit the shown image (the preview's corner, scaled) into the swapchain image.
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
// preview target's top-left corner. Returns the pixels rendered.
uint32_t Viewer::record_preview(VkCommandBuffer cmd, FrameRecord& rec) {
  uint64_t full_pixels = uint64_t(full_->width()) * full_->height();
  float scale = budget_.preview_scale(full_pixels);
  preview_w_ = std::max(1u, uint32_t(std::lround(full_->width() * scale)));
  preview_h_ = std::max(1u, uint32_t(std::lround(full_->height() * scale)));
  gpu::RenderParams params = params_for(preview_w_, preview_h_);
  preview_->record_clear_stats(cmd);
  render_pass_.record_params(cmd, *preview_binding_, params);
  ProgressiveSchedule one;
  one.reset(preview_w_ * preview_h_, 1, rays_per_sample(params), controls_.render.dispatch_ray_budget);
  for (const gpu::RenderPush& push : one.next(uint64_t(preview_w_) * preview_h_))
    render_pass_.record(cmd, *preview_binding_, push);
  rec.moving = true;
  rec.pixel_samples = uint64_t(preview_w_) * preview_h_;
  rec.width = preview_w_;
  rec.height = preview_h_;
  preview_valid_ = true;
  return preview_w_ * preview_h_;
}

// A still camera: the next samples of the full-size accumulation.
void Viewer::record_refinement(VkCommandBuffer cmd, FrameRecord& rec) {
  uint32_t pixels = full_->width() * full_->height();
  gpu::RenderParams params = params_for(full_->width(), full_->height());
  if (restart_) {
    schedule_.reset(pixels, params.spp, rays_per_sample(params), controls_.render.dispatch_ray_budget);
    restart_ = false;
  }
  full_->record_clear_stats(cmd);
  render_pass_.record_params(cmd, *full_binding_, params);
  uint64_t budget = controls_.spp_per_frame ? uint64_t(controls_.spp_per_frame) * pixels : budget_.still_pixel_samples();
  uint64_t before = schedule_.pixel_samples_done();
  for (const gpu::RenderPush& push : schedule_.next(schedule_.done() ? 0 : budget))
    render_pass_.record(cmd, *full_binding_, push);
  rec.pixel_samples = schedule_.pixel_samples_done() - before;
  rec.width = full_->width();
  rec.height = full_->height();
}

void Viewer::log_finished(const FrameRecord& r) {
  log_.push_back(r);
  last_measured_ = r;
  if (r.pixel_samples > 0) budget_.record(r.pixel_samples, r.render_ms, std::max(0.0, r.ms - r.render_ms));
  // The heat views' colour scale: the most any camera ray of the first
  // measured frame of this view needed (set once, so that the legend holds
  // while samples accumulate).
  bool heat = r.view_mode == gpu::VIEW_HEAT_NODES || r.view_mode == gpu::VIEW_HEAT_TRIANGLES;
  if (heat && r.view_mode == controls_.render.view_mode && heat_range_mode_ != r.view_mode && r.max_count > 0) {
    auto_heat_range_ = float(r.max_count);
    heat_range_mode_ = r.view_mode;
  }
}

// --- Input, controls and script ---------------------------------------------------

void Viewer::handle_keys(const FrameInput& input) {
  if (overlay_.wants_keyboard()) return;
  for (int key : input.keys_pressed) {
    if (key == GLFW_KEY_ESCAPE) quit_ = true;
    if (key == GLFW_KEY_H) controls_.overlay_visible = !controls_.overlay_visible;
    if (key == GLFW_KEY_P) {
      std::string name = scene_stem(scene_.scene->source) + "-" + std::to_string(shown_.spp) + "spp.png";
      for (int i = 2; std::filesystem::exists(name); ++i)
        name = scene_stem(scene_.scene->source) + "-" + std::to_string(shown_.spp) + "spp-" + std::to_string(i) + ".png";
      write_screenshot(name);
    }
  }
}

void Viewer::apply_controls(const ViewerControls& before) {
  const ViewerControls& now = controls_;
  if (now.builder != before.builder) request_build(now.builder);
  // Exposure and tone curve only change the display pass: no restart.
  if (!(now.render == before.render)) reconfigure();
  if (now.render.view_mode != before.render.view_mode) heat_range_mode_ = UINT32_MAX;
}

void Viewer::run_script_actions() {
  while (next_action_ < script_.size() && script_[next_action_].frame <= frame_index_) {
    const ViewAction& a = script_[next_action_++];
    try {
      apply_action(a);
    } catch (const Error& e) {
      throw Error(options_.script + ":" + std::to_string(a.line) + ": " + a.name + ": " + e.what());
    }
  }
}

void Viewer::apply_action(const ViewAction& a) {
  ViewerControls before = controls_;
  auto number = [&](size_t i) { return std::stod(a.args[i]); };
  if (a.name == "resize") window_.set_size(uint32_t(number(0)), uint32_t(number(1)));
  else if (a.name == "minimise") {
    window_.iconify();
    window_.simulate_minimised(true);
  } else if (a.name == "restore") {
    window_.simulate_minimised(false);
    window_.restore();
  } else if (a.name == "builder") controls_.builder = parse_builder(a.args[0]);
  else if (a.name == "sampler") controls_.render.sampler = parse_sampler(a.args[0]);
  else if (a.name == "filter") controls_.render.filter = parse_filter(a.args[0]);
  else if (a.name == "view") controls_.render.view_mode = parse_view_mode(a.args[0]);
  else if (a.name == "spp-per-frame") controls_.spp_per_frame = a.args[0] == "auto" ? 0 : uint32_t(number(0));
  else if (a.name == "shadows") controls_.render.shadows = a.args[0] == "on";
  else if (a.name == "ao") controls_.render.ao_samples = uint32_t(number(0));
  else if (a.name == "ao-distance") controls_.render.ao_distance = float(number(0));
  else if (a.name == "exposure") controls_.tone.exposure = float(number(0));
  else if (a.name == "load") request_load(a.args[0]);
  else if (a.name == "window-screenshot") {
    if (!swapchain_.readable()) throw Error("this surface's images cannot be read back");
    window_shot_path_ = a.args[0];
  }
  else if (a.name == "screenshot") {
    VK_CHECK(vkDeviceWaitIdle(context_.device()));
    write_screenshot(a.args[0]);
  } else if (a.name == "orbit") rig_.orbit(float(number(0)), float(number(1)));
  else if (a.name == "pan") rig_.pan(float(number(0)), float(number(1)));
  else if (a.name == "zoom") rig_.zoom(float(number(0)));
  else if (a.name == "key") {
    FrameInput keys;
    const std::string& k = a.args[0];
    int key = k == "f" ? GLFW_KEY_F : k == "r" ? GLFW_KEY_R : k == "h" ? GLFW_KEY_H : k == "p" ? GLFW_KEY_P
              : k == "escape" ? GLFW_KEY_ESCAPE : -1;
    if (key < 0) throw Error("unknown key '" + k + "' (f, r, h, p, escape)");
    keys.keys_pressed.push_back(key);
    handle_keys(keys);
    if (key == GLFW_KEY_F || key == GLFW_KEY_R)
      apply_camera_input(rig_, keys, window_, window_.framebuffer_extent(), scene_.bounds, 0.0, false, true);
  }
  if (controls_.render.ao_samples > 1024) throw Error("ao must be 0 to 1024");
  apply_controls(before);
}

// --- Outputs ------------------------------------------------------------------------

void Viewer::write_screenshot(const std::string& path) {
  if (!shown_.target) {
    message_ = "no image to write yet";
    return;
  }
  VK_CHECK(vkDeviceWaitIdle(context_.device()));
  std::vector<uint32_t> all = shown_.target->download_display(context_);
  std::vector<uint32_t> crop(size_t(shown_.width) * shown_.height);
  for (uint32_t y = 0; y < shown_.height; ++y)
    std::copy_n(all.begin() + ptrdiff_t(size_t(y) * shown_.target->width()), shown_.width,
                crop.begin() + ptrdiff_t(size_t(y) * shown_.width));
  std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  write_png_rgba8(path, shown_.width, shown_.height, crop);
  message_ = "wrote " + path;
  say("wrote " + path + " (" + std::to_string(shown_.width) + "x" + std::to_string(shown_.height) + ", " +
      std::to_string(shown_.spp) + " spp" + (shown_.target == &*preview_ ? ", the moving camera's preview" : "") +
      ")");
}

// The swapchain image as presented (overlay included), into a host buffer.
void Viewer::record_window_copy(VkCommandBuffer cmd, uint32_t image) {
  VkExtent2D e = swapchain_.extent();
  window_shot_.emplace(context_, VkDeviceSize(e.width) * e.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       MemoryKind::HostVisible);
  VkImage src = swapchain_.image(image);
  image_barrier(cmd, src, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {e.width, e.height, 1};
  vkCmdCopyImageToBuffer(cmd, src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, window_shot_->get(), 1, &region);
  image_barrier(cmd, src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0);
  host_read_barrier(cmd);
}

void Viewer::write_window_screenshot() {
  VK_CHECK(vkQueueWaitIdle(context_.queue()));
  VkExtent2D e = swapchain_.extent();
  std::vector<uint32_t> pixels(size_t(e.width) * e.height);
  std::memcpy(pixels.data(), window_shot_->mapped(), pixels.size() * 4);
  bool bgra = swapchain_.format() == VK_FORMAT_B8G8R8A8_UNORM || swapchain_.format() == VK_FORMAT_B8G8R8A8_SRGB;
  for (uint32_t& p : pixels) {
    if (bgra) p = (p & 0xff00ff00u) | (p & 0xffu) << 16 | (p >> 16 & 0xffu);
    p |= 0xff000000u;  // the window is opaque
  }
  std::filesystem::path path(window_shot_path_);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  write_png_rgba8(window_shot_path_, e.width, e.height, pixels);
  say("wrote " + window_shot_path_ + " (the window, " + std::to_string(e.width) + "x" + std::to_string(e.height) + ")");
  window_shot_path_.clear();
  window_shot_.reset();
}

ViewerReadout Viewer::readout() const {
  ViewerReadout r;
  r.scene = scene_.scene->source;
  r.device = context_.info().name;
  r.triangles = scene_.scene->triangle_count();
  r.frame_ms = last_measured_.ms;
  r.fps = last_measured_.ms > 0 ? 1000.0 / last_measured_.ms : 0.0;
  r.mrays = last_measured_.mrays();
  r.spp = shown_.spp;
  r.target_spp = controls_.render.spp;
  r.width = shown_.width;
  r.height = shown_.height;
  r.preview = shown_.target && shown_.target == &*preview_;
  r.bvh = scene_.readout;
  if (job_.busy()) r.busy = job_.what() + " (" + std::to_string(int(job_.elapsed_ms() / 1000)) + " s)";
  r.message = message_;
  r.scalar_range = display_push(path_ ? path_camera_ : rig_.camera()).range_max;
  r.scalar_unit = scalar_unit(controls_.render.view_mode);
  return r;
}

void Viewer::write_json() const {
  nlohmann::json frames = nlohmann::json::array();
  for (const FrameRecord& r : log_) frames.push_back(frame_json(r));
  nlohmann::json j = {
      {"scene", scene_.scene->source},
      {"triangles", scene_.scene->triangle_count()},
      {"device", context_.info().name},
      {"builder", builder_name(scene_.builder)},
      {"window", {options_.width, options_.height}},
      {"present_mode", present_mode_name(swapchain_.present_mode())},
      {"target_frame_ms", options_.target_frame_ms},
      {"spp_per_frame", controls_.spp_per_frame},
      {"spp_target", controls_.render.spp},
      {"warmup_frames", options_.warmup_frames},
      {"first_image_ms", first_image_ms_},
      {"events", events_},
      {"summary",
       {{"all", summary_json(summarize_frames(log_, options_.warmup_frames))},
        {"still", summary_json(summarize_frames(log_, options_.warmup_frames, 0))},
        {"moving", summary_json(summarize_frames(log_, options_.warmup_frames, 1))}}},
      {"frames", frames}};
  std::filesystem::path p(options_.json);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream f(options_.json);
  f << j.dump(1) << "\n";
  if (!f) throw Error(options_.json + ": cannot write");
}

}  // namespace

void run_viewer(const ViewerOptions& options) {
  Viewer viewer(options);
  viewer.run();
}

}  // namespace vkrt::view
