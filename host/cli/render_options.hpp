// The render options `vkrt render` and `vkrt view` share, parsed into
// RenderSettings (whose defaults they are: render_settings.hpp).
#pragma once
#include <string>

#include "cli/args.hpp"
#include "render/render_settings.hpp"

namespace vkrt::cli {

// The options of render_option_group() (options.hpp) into RenderSettings.
RenderSettings parse_render_settings(const Args& args);

}  // namespace vkrt::cli
