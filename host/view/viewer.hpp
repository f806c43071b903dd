// vkrt view: the interactive viewer. A GLFW window whose swapchain shows
// the render pass's progressive accumulation (the same RenderPass and
// display pass as `vkrt render`), with an ImGui overlay, camera control,
// live builder switching, inspection views, and scripted runs for tests
// and benchmarks. docs/viewer.md describes it for users.
#pragma once
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/build_bvh.hpp"
#include "interactive/view_script.hpp"
#include "render/render_settings.hpp"
#include "render/tone_map.hpp"
#include "scene/gltf_loader.hpp"
#include "vk/context.hpp"

namespace vkrt::view {

struct ViewerOptions {
  std::string scene;                  // "" = the built-in scene
  uint32_t width = 1280, height = 720;  // the window's initial size; the render follows the window
  BuilderKind builder = DEFAULT_BUILDER;
  Accel layout = DEFAULT_ACCEL;  // every BVH the viewer builds is traced in it
  RenderSettings settings;            // spp = the accumulation target; width/height unused
  ToneMap tone;
  uint32_t spp_per_frame = 0;         // 0: as many as the frame-time budget allows
  double target_frame_ms = 33.0;
  VkPresentModeKHR present_mode = VK_PRESENT_MODE_FIFO_KHR;
  uint32_t frames = 0;                // 0: until the window is closed
  uint32_t warmup_frames = 10;        // not counted in the --json summary
  std::string screenshot;             // written after the last frame
  std::string json;                   // per-frame measurements and their summary
  std::string camera_path;            // "orbit" or a JSON key file (camera_path.hpp)
  // The first scene's start camera for a width x height window (vkrt view's
  // --camera/--eye/--look-at/--up/--fov); empty: scene_camera. Scenes loaded
  // later (a dropped file, a script's load) start from scene_camera.
  std::function<Camera(const Scene&, uint32_t width, uint32_t height)> start_camera;
  // --focus-on: the first scene's focus distance from its start camera.
  std::function<float(const Scene&, const Camera&, uint32_t width, uint32_t height)> start_focus;
  std::string script;                 // the script's path, for messages
  std::vector<ViewAction> script_actions;  // load_view_script(script): parsed before the window opens
  bool overlay = true;
  bool quiet = false;
  // A kernel that is not compiled yet: compiled in the background while
  // the window keeps presenting (false), or waited for by the frame that
  // needs it (true: scripted runs, so that their frames are deterministic).
  bool wait_for_kernels = false;
  ContextOptions context;
  GltfLoadOptions load;               // --allow-external-paths, --animation (what plays), --time
  // A scene's animation (Deformation) plays from `start_time` (none: its
  // first key), looping unless `loop` is off; `paused`: starts paused.
  // `animation_step` > 0: each frame advances the animation by this many
  // seconds instead of the wall-clock time since the last (recordings,
  // benchmarks, tests: the same poses every run).
  std::optional<double> start_time;
  bool loop = true;
  bool paused = false;
  double animation_step = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();  // for time to first image
};

// Opens the window and runs until it closes, Esc, or options.frames.
// Throws NoDisplayError (window.hpp) without a display, vkrt::Error otherwise.
void run_viewer(const ViewerOptions& options);

}  // namespace vkrt::view
