// The render options `vkrt render` and `vkrt view` share, parsed into
// RenderSettings (whose defaults they are: render_settings.hpp).
#pragma once
#include <string>

#include "cli/args.hpp"
#include "render/render_settings.hpp"
#include "scene/scene.hpp"

namespace vkrt::cli {

// The options of render_option_group() (options.hpp) into RenderSettings.
RenderSettings parse_render_settings(const Args& args);

// --focus-on X,Y: a pixel position (from the top left, non-negative finite
// numbers); throws vkrt::Error naming the option otherwise.
glm::vec2 parse_focus_pixel(const std::string& value);

// With --focus-on, settings.focus_distance becomes the depth of what the
// ray through that pixel of `camera` hits (an error naming the pixel when
// it hits nothing); says so unless quiet.
void apply_focus_on(const Args& args, const Scene& scene, const Camera& camera, RenderSettings& settings);

}  // namespace vkrt::cli
