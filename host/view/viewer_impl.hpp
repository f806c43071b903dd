// The viewer's state and its parts, private to host/view: viewer.cpp (set-up
// and the frame loop), viewer_record.cpp (what a frame records),
// viewer_scenes.cpp (background loads and builds), viewer_input.cpp (keys,
// overlay controls, scripts), viewer_animation.cpp (a scene's animation
// played) and viewer_outputs.cpp (screenshots, the overlay's readout, JSON).
#pragma once
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpu/display_pass.hpp"
#include "gpu/lbvh_builder.hpp"
#include "gpu/render_pass.hpp"
#include "interactive/frame_log.hpp"
#include "interactive/view_script.hpp"
#include "render/camera_path.hpp"
#include "render/camera_rig.hpp"
#include "render/frame_budget.hpp"
#include "render/progressive.hpp"
#include "render/view_mode_image.hpp"
#include "view/frame_slot.hpp"
#include "view/overlay.hpp"
#include "view/overlay_panel.hpp"
#include "view/swapchain.hpp"
#include "view/viewer.hpp"
#include "view/viewer_scene.hpp"
#include "view/window.hpp"
#include "vk/unique_handle.hpp"

namespace vkrt::view {

using Clock = std::chrono::steady_clock;
inline constexpr uint32_t FRAMES_IN_FLIGHT = 2;
// A camera that moved within this time still counts as moving (mouse
// events do not arrive every frame).
inline constexpr double MOVING_HOLD_MS = 150.0;

inline double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}
// The unit of a view mode's colour scale.
std::string scalar_unit(uint32_t view_mode);
std::string scene_stem(const std::string& source);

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

  // viewer.cpp
  bool frame();
  bool ensure_swapchain();
  void skip_frame(bool minimised);
  void submit_and_present(FrameSlot& slot, uint32_t image, VkResult acquired, double acquire_ms);
  // viewer_record.cpp
  void recreate_targets(VkExtent2D extent);
  void rebind();
  void restart() {
    restart_ = true;
    preview_valid_ = false;
  }
  // A new configuration (scene, BVH, render settings): its cost is unknown,
  // and frames still in flight measured the old one.
  void reconfigure() {
    restart();
    budget_.reset();
    epoch_++;
  }
  const Camera& camera() const { return path_ ? path_camera_ : rig_.camera(); }
  gpu::RenderParams params_for(uint32_t width, uint32_t height) const;
  gpu::DisplayPush display_push() const;
  // Which kernels this frame renders with: the scene's when compiled; while
  // they compile in the background the fast ones (FAST_FEATURES) when
  // those are; else none (the window shows the last image).
  enum class KernelSet { Scene, Fast, None };
  KernelSet choose_kernels();
  RenderBinding& binding_for(bool preview);
  void record_frame(FrameSlot& slot, uint32_t image, bool moving);
  void record_preview(VkCommandBuffer cmd, FrameRecord& rec);
  void record_refinement(VkCommandBuffer cmd, FrameRecord& rec);
  void log_finished(const FrameRecord& r);
  // viewer_scenes.cpp
  void poll_jobs();
  void request_build(BuilderKind builder);
  void request_load(const std::string& path);
  void start_or_queue(std::function<void()> start);
  // The pipelines a GPU build with `builder` runs (none for a CPU builder).
  std::vector<PipelineDesc> gpu_build_pipelines(BuilderKind builder) const;
  // Starts the render kernels' compiles for a scene of this shading: the
  // fast ones first (the first image), then the scene's own.
  void start_kernel_compiles(const GpuShading& shading);
  void install_scene(PreparedScene prepared);
  // viewer_input.cpp
  void handle_keys(const FrameInput& input);
  void press_key(int key);
  void handle_panel(const PanelRequests& requests);
  void apply_controls(const ViewerControls& before);
  void run_script_actions();
  void apply_action(const ViewAction& a);
  // viewer_animation.cpp
  // The animation of `next` (about to be shown) set up: its BVH updated per
  // frame from now on; a builder switch (not a new scene) keeps its time.
  void start_animation(ViewerScene& next, bool new_scene);
  // Advances the playing animation (or takes the slider's time) and, when
  // the time changed, poses the scene and updates its BVH: into `rec`.
  void advance_animation(FrameRecord& rec);
  // viewer_outputs.cpp
  void write_screenshot(const std::string& path);
  void key_screenshot();
  void record_window_copy(VkCommandBuffer cmd, uint32_t image);
  void write_window_screenshot();
  ViewerReadout readout() const;
  void write_json() const;
  void say(const std::string& line) const;
  // The scene's warnings, what vkrt did not apply, and what lights it.
  void say_scene_notes() const;

  ViewerOptions options_;
  Window window_;
  Context context_;
  KernelCache& kernel_cache_;  // the context's: what compiles in the background
  Swapchain swapchain_;
  Overlay overlay_;
  RenderPass render_pass_;
  DisplayPass display_pass_;
  LbvhBuilder lbvh_;
  UniqueHandle<VkCommandPool> command_pool_;
  std::vector<std::unique_ptr<FrameSlot>> slots_;

  ViewerScene scene_;
  uint64_t generation_ = 0;
  SceneJob job_;
  std::function<void()> queued_job_;
  std::string job_kind_;                 // "builder" or "load"
  Clock::time_point job_requested_;      // of the running job
  MetricsJob metrics_;

  std::optional<RenderTarget> full_, preview_;
  std::optional<RenderBinding> full_binding_, preview_binding_;
  std::optional<RenderBinding> fast_full_binding_, fast_preview_binding_;  // FAST_FEATURES
  KernelSet kernels_ = KernelSet::Scene;  // the set the accumulation was rendered with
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
  uint32_t epoch_ = 0;                   // counts reconfigure()
  bool restart_ = true;
  bool preview_valid_ = false;
  uint32_t preview_w_ = 0, preview_h_ = 0;
  ShownImage shown_;
  bool posed_ = false;                   // the BVH holds the pose of posed_time_
  bool hold_first_ = true;               // a new scene's first frame poses its start time, not advanced
  double posed_time_ = 0;                // the animation time the BVH holds
  Clock::time_point anim_tick_{};        // when the animation last advanced
  FrameUpdate last_update_;
  bool anim_started_ = false;
  float auto_heat_range_ = 0;            // measured, per scene, builder and view mode
  uint32_t heat_range_mode_ = UINT32_MAX;

  size_t next_action_ = 0;
  bool first_scene_installed_ = false;  // options_.start_camera is for the first scene only
  uint32_t frame_index_ = 0;
  std::vector<FrameRecord> log_;
  FrameRecord last_measured_;
  Clock::time_point last_frame_end_;
  double first_image_ms_ = -1;
  nlohmann::json events_ = nlohmann::json::array();
  std::string message_;
  bool quit_ = false;
  std::string window_shot_path_;         // a window screenshot asked for this frame
  std::optional<Buffer> window_shot_;    // its copy of the swapchain image,
  VkExtent2D window_shot_extent_{};      // of this size
  VkFormat window_shot_format_ = VK_FORMAT_UNDEFINED;
};

}  // namespace vkrt::view
