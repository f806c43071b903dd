// Per-frame measurements of the viewer (vkrt view --json) and their
// summary. Times in milliseconds; GPU times are timestamp differences.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "util/summary.hpp"

namespace vkrt {

struct FrameRecord {
  uint32_t frame = 0;
  bool rendered = false;    // false while minimised (nothing drawn or presented)
  bool moving = false;      // a moving camera: the preview was rendered
  double ms = 0;            // wall time from the previous frame's end to this one's
  double render_ms = 0;     // GPU: the render dispatches (trace + shading)
  double display_ms = 0;    // GPU: the display pass (tone map, encoding)
  double copy_ms = 0;       // GPU: the blit into the swapchain image
  double overlay_ms = 0;    // GPU: the overlay's draw
  double overlay_cpu_ms = 0;  // CPU: building the overlay's draw lists
  double present_ms = 0;    // CPU: acquire + submit + present calls (waits included)
  uint64_t pixel_samples = 0;  // camera samples rendered this frame
  uint64_t rays = 0;        // rays traced this frame (the render's counters)
  uint32_t view_mode = 0;   // VIEW_* of the render
  uint32_t epoch = 0;       // the viewer's configuration (scene, BVH, settings) count: measurements of older ones are not used
  uint32_t max_count = 0;   // heat views: the most nodes or triangles a camera ray needed
  uint32_t spp = 0;         // samples every pixel has after this frame
  uint32_t width = 0, height = 0;  // the rendered size (the preview's when moving)
  bool compiling = false;   // nothing rendered: the kernels compile in the background (the last image shown)
  bool fast_kernels = false;  // rendered with the fast kernels while the scene's compile
  // A playing animation (gpu/animated_accel.hpp FrameUpdate), when this
  // frame posed the scene anew (`posed`).
  bool posed = false;
  double anim_time = 0;     // seconds
  double evaluate_ms = 0;   // CPU: the animation's curves, node transforms, joint matrices
  double pose_ms = 0;       // GPU: skinning and morphing (and the normals)
  double refit_ms = 0;      // GPU: the refit
  bool rebuilt = false;     // the rule rebuilt the tree
  double rebuild_ms = 0;    // GPU: the rebuild
  double sah_ms = 0;        // wall: the refitted tree's SAH cost for the rule (on the GPU: bvh_sah_pass.hpp)
  double top_gpu_ms = 0;    // GPU: two levels, the top level's build over the moved instances
  double update_ms = 0;     // wall: the whole update (the waits for frames in flight included)
  uint64_t resident_bytes = 0;  // the process's resident memory as the frame began (lavapipe: device memory too)
  double mrays() const { return render_ms > 0 ? double(rays) / (render_ms * 1e3) : 0.0; }
};

struct FrameSummary {
  uint32_t frames = 0;       // rendered frames counted (after the warm-up)
  Summary ms;                // per frame, wall time
  double fps = 0;            // 1000 / median ms
  Summary mrays;
  // Shares of the summed frame time (wall): GPU render, display, copy,
  // overlay (GPU + CPU) and the rest (present, waits, CPU work).
  double share_render = 0, share_display = 0, share_copy = 0, share_overlay = 0, share_rest = 0;
};

// Summary of the rendered frames from index `warmup` on, optionally only
// the moving (or only the still) ones: `moving` -1 all, 0 still, 1 moving.
FrameSummary summarize_frames(const std::vector<FrameRecord>& frames, size_t warmup, int moving = -1);

// A frame's figures; an "animation" object on frames that posed the scene.
nlohmann::json frame_json(const FrameRecord& r);
nlohmann::json summary_json(const FrameSummary& s);

}  // namespace vkrt
