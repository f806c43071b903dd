#include "view/overlay_panel.hpp"

#include <cstdio>

#include <imgui.h>

#include "colour_scale.h"
#include "render/render_settings.hpp"

namespace vkrt::view {

namespace {

// A combo over named choices; returns true when the choice changed.
template <typename Name>
bool choice(const char* label, uint32_t& value, uint32_t count, Name name) {
  bool changed = false;
  if (ImGui::BeginCombo(label, name(value).c_str())) {
    for (uint32_t i = 0; i < count; ++i) {
      bool selected = i == value;
      if (ImGui::Selectable(name(i).c_str(), selected) && !selected) {
        value = i;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

std::string file_name(const std::string& path) {
  size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The GPU build's passes with the radix sort's (sort.hist0, sort.scan0, ...)
// summed into one line.
std::vector<std::pair<std::string, double>> grouped_passes(const std::vector<std::pair<std::string, double>>& passes) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [name, ms] : passes) {
    std::string group = name.substr(0, name.find('.'));
    if (!out.empty() && out.back().first == group) out.back().second += ms;
    else out.emplace_back(group, ms);
  }
  return out;
}

void stats_section(const ViewerReadout& r) {
  ImGui::Text("%s", file_name(r.scene).c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", r.scene.c_str());
  ImGui::Text("%u triangles on %s", r.triangles, r.device.c_str());
  ImGui::Separator();
  ImGui::Text("frame %.1f ms (%.1f fps)", r.frame_ms, r.fps);
  ImGui::Text("%.2f Mrays/s", r.mrays);
  ImGui::Text("%u / %u spp at %ux%u%s", r.spp, r.target_spp, r.width, r.height, r.preview ? " (preview)" : "");
  // Kernels compiling in the background: the window shows the last image,
  // or the fast kernels' (no textures, normal maps or alpha) meanwhile.
  for (const std::string& k : r.compiling) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "compiling %s", k.c_str());
  if (r.fast_kernels) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "fast kernels: no textures until compiled");
}

void bvh_section(const BvhReadout& b) {
  if (!ImGui::CollapsingHeader("BVH", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Text("%s: built in %.1f ms", b.builder.c_str(), b.build_ms);
  if (b.gpu_ms > 0) {
    std::string line;
    char part[64];
    for (const auto& [name, ms] : grouped_passes(b.passes)) {
      std::snprintf(part, sizeof part, "%s%s %.2f", line.empty() ? "" : ", ", name.c_str(), ms);
      line += part;
    }
    ImGui::Text("GPU passes %.2f ms: %s", b.gpu_ms, line.c_str());
  }
  ImGui::Text("%u nodes, %.1f MiB", b.nodes, double(b.bytes) / (1 << 20));
  if (!b.levels.empty()) {
    ImGui::Text("%s", b.levels.c_str());
    ImGui::TextDisabled("SAH cost: measured for one level only");
  } else if (b.metrics_ready) {
    ImGui::Text("SAH cost %.2f, depth %u", b.sah_cost, b.max_depth);
    if (b.sah_ratio > 0) ImGui::Text("SAH ratio to sweep %.3f", b.sah_ratio);
    else ImGui::TextDisabled("SAH ratio to sweep: computing");
  } else {
    ImGui::TextDisabled("SAH cost: computing");
  }
}

// The colour scale with its range, for the scalar view modes.
void legend(const ViewerReadout& r) {
  ImGui::Text("colour scale: %s", r.scalar_unit.c_str());
  ImVec2 p = ImGui::GetCursorScreenPos();
  float width = ImGui::GetContentRegionAvail().x, height = 14.0f;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const uint32_t segments = 32;
  for (uint32_t i = 0; i < segments; ++i) {
    glm::vec3 a = gpu::colour_scale(float(i) / segments), b = gpu::colour_scale(float(i + 1) / segments);
    ImU32 ca = ImGui::ColorConvertFloat4ToU32(ImVec4(a.x, a.y, a.z, 1.0f));
    ImU32 cb = ImGui::ColorConvertFloat4ToU32(ImVec4(b.x, b.y, b.z, 1.0f));
    float x0 = p.x + width * float(i) / segments, x1 = p.x + width * float(i + 1) / segments;
    draw->AddRectFilledMultiColor(ImVec2(x0, p.y), ImVec2(x1, p.y + height), ca, cb, cb, ca);
  }
  ImGui::Dummy(ImVec2(width, height));
  ImGui::Text("0");
  ImGui::SameLine(std::max(width - 60.0f, 40.0f));
  ImGui::Text("%.3g", r.scalar_range);
}

void animation_section(ViewerControls& c, const AnimationReadout& a) {
  if (a.name.empty() || !ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Text("%s", a.name.c_str());
  if (ImGui::Button(c.playing ? "pause (space)" : "play (space)")) c.playing = !c.playing;
  ImGui::SameLine();
  ImGui::Checkbox("loop", &c.loop);
  ImGui::SliderFloat("time", &c.anim_time, float(a.start), float(std::max(a.end, a.start + 1e-3)), "%.3f s");
  const FrameUpdate& u = a.last;
  if (a.two_levels) {  // rigid motion: the top level only
    ImGui::Text("evaluate %.2f ms, top level %.2f ms GPU", u.evaluate_ms, u.top_gpu_ms);
    if (u.hidden) ImGui::Text("%u instances not drawn at this pose (scaled to 0 or untraceable)", u.hidden);
    return;
  }
  ImGui::Text("evaluate %.2f ms, pose %.2f, refit %.2f%s", u.evaluate_ms, u.pose_gpu_ms, u.refit_gpu_ms,
              u.rebuilt ? ", rebuilt" : "");
  if (u.rebuilt) ImGui::Text("rebuild %.2f ms GPU", u.rebuild_gpu_ms);
  ImGui::Text("SAH %.3fx its build's; %u rebuilds", u.built_sah > 0 ? u.sah / u.built_sah : 1.0, a.rebuilds);
}

void controls_section(ViewerControls& c, const ViewerReadout& r, PanelRequests& requests) {
  if (!ImGui::CollapsingHeader("Controls", ImGuiTreeNodeFlags_DefaultOpen)) return;
  std::vector<BuilderKind> builders = all_builders();
  uint32_t b = 0;
  for (uint32_t i = 0; i < builders.size(); ++i)
    if (builders[i] == c.builder) b = i;
  if (choice("builder", b, uint32_t(builders.size()), [&](uint32_t i) { return builder_name(builders[i]); }))
    c.builder = builders[b];
  if (!r.busy.empty()) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "%s", r.busy.c_str());
  choice("view", c.render.view_mode, gpu::VIEW_MODE_COUNT, view_mode_name);
  choice("integrator", c.render.integrator, gpu::INTEGRATOR_PATH + 1, integrator_name);
  if (c.render.integrator == gpu::INTEGRATOR_PATH) {
    int bounces = int(c.render.max_bounces);
    if (ImGui::SliderInt("bounces", &bounces, 1, 32)) c.render.max_bounces = uint32_t(bounces);
  }
  choice("sampler", c.render.sampler, gpu::SAMPLER_SOBOL + 1, sampler_name);
  choice("filter", c.render.filter, gpu::FILTER_GAUSSIAN + 1, filter_name);
  int spf = int(c.spp_per_frame);
  if (ImGui::SliderInt("spp/frame", &spf, 0, 64, spf == 0 ? "auto" : "%d")) c.spp_per_frame = uint32_t(spf);
  ImGui::Checkbox("shadows", &c.render.shadows);
  int ao = int(c.render.ao_samples);
  if (ImGui::SliderInt("AO rays", &ao, 0, 16)) c.render.ao_samples = uint32_t(ao);
  if (c.render.ao_samples > 0) ImGui::SliderFloat("AO distance", &c.render.ao_distance, 0.0f, 10.0f, c.render.ao_distance == 0 ? "default" : "%.3f",
                                           ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("exposure", &c.tone.exposure, -8.0f, 8.0f, "%.1f stops");
  // Depth of field: the thin lens's radius and the sharp distance (0: the scene centre's).
  ImGui::SliderFloat("aperture", &c.render.aperture, 0.0f, 10.0f, c.render.aperture == 0 ? "pinhole" : "%.4g",
                     ImGuiSliderFlags_Logarithmic);
  if (c.render.aperture > 0)
    ImGui::SliderFloat("focus distance", &c.render.focus_distance, 0.0f, 1000.0f,
                       c.render.focus_distance == 0 ? "scene centre" : "%.4g", ImGuiSliderFlags_Logarithmic);
  uint32_t curve = uint32_t(c.tone.curve);
  choice("tone curve", curve, 3, [](uint32_t k) { return tone_curve_name(ToneMap::Curve(k)); });
  c.tone.curve = ToneMap::Curve(curve);
  if (c.render.view_mode >= gpu::VIEW_DEPTH) {
    ImGui::SliderFloat("scale max", &c.scalar_range, 0.0f, std::max(4.0f * r.scalar_range, 1.0f),
                       c.scalar_range == 0 ? "auto" : "%.3g");
    legend(r);
  }
  if (ImGui::Button("screenshot (P)")) requests.screenshot = true;
  ImGui::SameLine();
  if (ImGui::Button("frame (F)")) requests.frame_scene = true;
  ImGui::SameLine();
  if (ImGui::Button("reset (R)")) requests.reset_camera = true;
}

}  // namespace

PanelRequests draw_panel(ViewerControls& controls, const ViewerReadout& readout) {
  PanelRequests requests;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::Begin("vkrt", nullptr, ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 22.0f);
  stats_section(readout);
  bvh_section(readout.bvh);
  animation_section(controls, readout.animation);
  controls_section(controls, readout, requests);
  if (!readout.message.empty()) ImGui::Text("%s", readout.message.c_str());
  ImGui::TextDisabled("drag: orbit, shift/middle: pan, wheel: zoom, right + WASD/QE: fly, H: hide");
  ImGui::PopTextWrapPos();
  ImGui::End();
  return requests;
}

}  // namespace vkrt::view
