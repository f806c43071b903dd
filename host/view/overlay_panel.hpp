// What the overlay shows (frame times, rays, samples, the scene and its
// BVH) and the controls it offers (builder, sampler, filter, samples per
// frame, shadows, AO, exposure, view mode, colour-scale range), drawn with
// Dear ImGui between Overlay::begin_frame and end_frame.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gpu/build_bvh.hpp"
#include "gpu/animated_accel.hpp"
#include "render/render_settings.hpp"
#include "render/tone_map.hpp"

namespace vkrt::view {

// Everything the user can change; the viewer compares the values before
// and after the panel to see what changed.
struct ViewerControls {
  BuilderKind builder = DEFAULT_BUILDER;
  // sampler, filter, view_mode, shadows, ao_samples, ao_distance (0: the
  // default) are the overlay's; the size follows the window, spp and seed
  // stay as given.
  RenderSettings render;
  ToneMap tone;
  uint32_t spp_per_frame = 0;  // 0: as many as the frame-time budget allows
  float scalar_range = 0.0f;   // top of the colour scale; 0: automatic
  bool overlay_visible = true;
  // A scene's animation: playing or paused, at this time, looping.
  bool playing = false;
  float anim_time = 0;
  bool loop = true;
};

// What the overlay says of a playing animation: which, its range, and the
// last update's steps (ms).
struct AnimationReadout {
  std::string name;  // empty: the scene does not animate
  double start = 0, end = 0;
  FrameUpdate last;
  uint32_t rebuilds = 0;
  bool two_levels = false;  // played by the top level (gpu/rigid_instances.hpp)
};

struct BvhReadout {
  std::string builder;
  double build_ms = 0;     // wall time of the build (GPU builders: submit to finish)
  double gpu_ms = 0;       // GPU builders: timestamps of the passes
  std::vector<std::pair<std::string, double>> passes;
  uint32_t nodes = 0;
  uint64_t bytes = 0;      // nodes + leaf-ordered triangles on the device
  // Two levels: "two levels: 3 distinct meshes, 12 instances" (nodes and bytes are
  // both levels'; the SAH readout is one level's and not measured); "" for one.
  std::string levels;
  bool metrics_ready = false;
  double sah_cost = 0;
  uint32_t max_depth = 0;
  double sah_ratio = 0;    // to the full-sweep SAH BVH; 0 while unknown
};

struct ViewerReadout {
  std::string scene;
  std::string device;
  uint32_t triangles = 0;
  double frame_ms = 0, fps = 0, mrays = 0;  // the last measured frame
  uint32_t spp = 0, target_spp = 0;
  uint32_t width = 0, height = 0;           // the rendered size
  bool preview = false;                     // a moving camera's reduced-size preview
  BvhReadout bvh;
  AnimationReadout animation;
  std::string busy;                         // a build or load running in the background
  std::vector<std::string> compiling;       // kernels compiling in the background (KernelCache)
  bool fast_kernels = false;                // the image is the fast kernels' while the scene's compile
  std::string message;                      // the last error, or where a screenshot went
  // The colour scale of the scalar view modes.
  float scalar_range = 0;
  std::string scalar_unit;
};

struct PanelRequests {
  bool screenshot = false;
  bool frame_scene = false;
  bool reset_camera = false;
};

PanelRequests draw_panel(ViewerControls& controls, const ViewerReadout& readout);

}  // namespace vkrt::view
