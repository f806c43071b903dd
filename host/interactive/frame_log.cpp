#include "interactive/frame_log.hpp"

namespace vkrt {

FrameSummary summarize_frames(const std::vector<FrameRecord>& frames, size_t warmup, int moving) {
  FrameSummary s;
  std::vector<double> ms, mrays;
  double total = 0, render = 0, display = 0, copy = 0, overlay = 0;
  for (size_t i = warmup; i < frames.size(); ++i) {
    const FrameRecord& r = frames[i];
    if (!r.rendered || (moving >= 0 && r.moving != (moving == 1))) continue;
    ms.push_back(r.ms);
    if (r.rays > 0) mrays.push_back(r.mrays());
    total += r.ms;
    render += r.render_ms;
    display += r.display_ms;
    copy += r.copy_ms;
    overlay += r.overlay_ms + r.overlay_cpu_ms;
  }
  s.frames = uint32_t(ms.size());
  s.ms = summarize(ms);
  s.mrays = summarize(mrays);
  s.fps = s.ms.median > 0 ? 1000.0 / s.ms.median : 0.0;
  if (total > 0) {
    s.share_render = render / total;
    s.share_display = display / total;
    s.share_copy = copy / total;
    s.share_overlay = overlay / total;
    s.share_rest = std::max(0.0, 1.0 - s.share_render - s.share_display - s.share_copy - s.share_overlay);
  }
  return s;
}

nlohmann::json frame_json(const FrameRecord& r) {
  nlohmann::json j = {{"frame", r.frame},           {"rendered", r.rendered},         {"moving", r.moving},
          {"ms", r.ms},                 {"render_ms", r.render_ms},       {"display_ms", r.display_ms},
          {"copy_ms", r.copy_ms},       {"overlay_ms", r.overlay_ms},     {"overlay_cpu_ms", r.overlay_cpu_ms},
          {"present_ms", r.present_ms}, {"pixel_samples", r.pixel_samples}, {"rays", r.rays},
          {"mrays", r.mrays()},         {"spp", r.spp},                   {"width", r.width},
          {"height", r.height},         {"view_mode", r.view_mode},       {"max_count", r.max_count},
          {"compiling", r.compiling},   {"fast_kernels", r.fast_kernels}, {"resident_mib", r.resident_bytes / 1048576.0}};
  if (r.posed)
    j["animation"] = {{"time", r.anim_time},       {"evaluate_ms", r.evaluate_ms}, {"pose_ms", r.pose_ms},
                      {"refit_ms", r.refit_ms},    {"rebuilt", r.rebuilt},         {"rebuild_ms", r.rebuild_ms},
                      {"sah_ms", r.sah_ms},        {"top_gpu_ms", r.top_gpu_ms},   {"update_ms", r.update_ms}};
  return j;
}

nlohmann::json summary_json(const FrameSummary& s) {
  return {{"frames", s.frames},
          {"fps_median", s.fps},
          {"frame_ms_median", s.ms.median},
          {"frame_ms_p95", s.ms.p95},
          {"frame_ms_max", s.ms.max},
          {"mrays_median", s.mrays.median},
          {"share", {{"render", s.share_render},
                     {"display", s.share_display},
                     {"copy", s.share_copy},
                     {"overlay", s.share_overlay},
                     {"rest", s.share_rest}}}};
}

}  // namespace vkrt
