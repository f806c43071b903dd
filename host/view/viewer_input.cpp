// What the user (or a script) does: keys, the overlay's buttons and
// controls, and script actions; each change restarts what it must.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "view/viewer_impl.hpp"
#include "vk/vk_check.hpp"

namespace vkrt::view {

void Viewer::press_key(int key) {
  if (key == GLFW_KEY_ESCAPE) quit_ = true;
  if (key == GLFW_KEY_H) controls_.overlay_visible = !controls_.overlay_visible;
  if (key == GLFW_KEY_P) key_screenshot();
  if (key == GLFW_KEY_R) rig_.reset();
  if (key == GLFW_KEY_SPACE && scene_.animated) controls_.playing = !controls_.playing;
  if (key == GLFW_KEY_F) {
    VkExtent2D e = swapchain_.valid() ? swapchain_.extent() : window_.framebuffer_extent();
    rig_.frame(scene_.bounds, float(e.width) / float(std::max(e.height, 1u)));
  }
}

// Keys typed into the overlay (none of its widgets takes text today) are
// the overlay's.
void Viewer::handle_keys(const FrameInput& input) {
  if (overlay_.wants_keyboard()) return;
  for (int key : input.keys_pressed) press_key(key);
}

// The overlay's buttons act at once: while a button is pressed ImGui also
// says it wants the keyboard, so they must not go through handle_keys.
void Viewer::handle_panel(const PanelRequests& requests) {
  if (requests.screenshot) press_key(GLFW_KEY_P);
  if (requests.frame_scene) press_key(GLFW_KEY_F);
  if (requests.reset_camera) press_key(GLFW_KEY_R);
}

void Viewer::apply_controls(const ViewerControls& before) {
  const ViewerControls& now = controls_;
  if (now.builder != before.builder) request_build(now.builder);
  // Exposure and tone curve only change the display pass: no restart.
  if (!(now.render == before.render)) reconfigure();
  if (now.render.view_mode != before.render.view_mode) heat_range_mode_ = UINT32_MAX;
}

void Viewer::run_script_actions() {
  const std::vector<ViewAction>& script = options_.script_actions;
  while (next_action_ < script.size() && script[next_action_].frame <= frame_index_) {
    const ViewAction& a = script[next_action_++];
    try {
      apply_action(a);
    } catch (const DeviceFault&) {
      throw;
    } catch (const Error& e) {
      throw Error(options_.script + ":" + std::to_string(a.line) + ": " + a.name + ": " + e.what());
    }
  }
}

// The arguments were checked when the script was parsed (view_script.cpp).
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
  else if (a.name == "integrator") controls_.render.integrator = parse_integrator(a.args[0]);
  else if (a.name == "bounces") controls_.render.max_bounces = uint32_t(number(0));
  else if (a.name == "spp-per-frame") controls_.spp_per_frame = a.args[0] == "auto" ? 0 : uint32_t(number(0));
  else if (a.name == "shadows") controls_.render.shadows = a.args[0] == "on";
  else if (a.name == "ao") controls_.render.ao_samples = uint32_t(number(0));
  else if (a.name == "ao-distance") controls_.render.ao_distance = float(number(0));
  else if (a.name == "exposure") controls_.tone.exposure = float(number(0));
  else if (a.name == "load") request_load(a.args[0]);
  else if (a.name == "play" || a.name == "pause") {
    if (!scene_.animated) throw Error("the scene has no animation");
    controls_.playing = a.name == "play";
  } else if (a.name == "time") {
    if (!scene_.animated) throw Error("the scene has no animation");
    controls_.anim_time = float(number(0));
  }
  else if (a.name == "window-screenshot") {
    if (!swapchain_.readable()) throw Error("this surface's images cannot be read back");
    window_shot_path_ = a.args[0];
  } else if (a.name == "screenshot") write_screenshot(a.args[0]);
  else if (a.name == "orbit") rig_.orbit(float(number(0)), float(number(1)));
  else if (a.name == "pan") rig_.pan(float(number(0)), float(number(1)));
  else if (a.name == "zoom") rig_.zoom(float(number(0)));
  else if (a.name == "key") {
    const std::string& k = a.args[0];
    press_key(k == "f"       ? GLFW_KEY_F
              : k == "r"     ? GLFW_KEY_R
              : k == "h"     ? GLFW_KEY_H
              : k == "p"     ? GLFW_KEY_P
              : k == "space" ? GLFW_KEY_SPACE
                             : GLFW_KEY_ESCAPE);
  }
  apply_controls(before);
}

}  // namespace vkrt::view
