// The render options `vkrt render` and `vkrt view` share, parsed into
// RenderSettings (whose defaults they are: render_settings.hpp).
#pragma once
#include <set>
#include <string>

#include "cli/args.hpp"
#include "render/render_settings.hpp"

namespace vkrt::cli {

// --sampler, --filter, --spp, --seed, --ao, --ao-distance, --view,
// --integrator, --bounces, --rr-depth, --env, --sky, --env-strength
std::set<std::string> render_valued_options();
// --no-shadows
std::set<std::string> render_flags();
RenderSettings parse_render_settings(const Args& args);

// The lines of `--help` for these options, with their defaults.
extern const char* const RENDER_OPTIONS_HELP;

}  // namespace vkrt::cli
