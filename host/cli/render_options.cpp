#include "cli/render_options.hpp"

#include <cmath>
#include <cstdio>

#include "check.hpp"
#include "cli/common.hpp"
#include "render/camera_setup.hpp"

namespace vkrt::cli {

namespace {

glm::vec3 parse_colour(const std::string& option, const std::string& value) {
  float r = 0, g = 0, b = 0;
  char rest = 0;
  if (std::sscanf(value.c_str(), "%f,%f,%f%c", &r, &g, &b, &rest) != 3 || !std::isfinite(r) || !std::isfinite(g) ||
      !std::isfinite(b) || r < 0 || g < 0 || b < 0)
    throw Error(option + " must be R,G,B with three non-negative numbers, got '" + value + "'");
  return {r, g, b};
}

}  // namespace

glm::vec2 parse_focus_pixel(const std::string& value) {
  float x = 0, y = 0;
  char rest = 0;
  if (std::sscanf(value.c_str(), "%f,%f%c", &x, &y, &rest) != 2 || !std::isfinite(x) || !std::isfinite(y) || x < 0 ||
      y < 0)
    throw Error("option --focus-on must be X,Y with two pixel coordinates (from the top left), got '" + value + "'");
  return {x, y};
}

RenderSettings parse_render_settings(const Args& args) {
  RenderSettings s;
  s.spp = args.uint_or("--spp", s.spp, 1, 1u << 20);
  s.sampler = parse_sampler(args.value_or("--sampler", sampler_name(s.sampler)));
  s.filter = parse_filter(args.value_or("--filter", filter_name(s.filter)));
  s.seed = args.uint_or("--seed", s.seed, 0, UINT32_MAX);
  s.ao_samples = args.uint_or("--ao", s.ao_samples, 0, 1024);
  s.ao_distance = args.float_or("--ao-distance", s.ao_distance, 1e-30f, 1e30f);  // absent: 0, the default distance
  s.shadows = !args.flag("--no-shadows");
  s.view_mode = parse_view_mode(args.value_or("--view", view_mode_name(s.view_mode)));
  s.integrator = parse_integrator(args.value_or("--integrator", integrator_name(s.integrator)));
  s.max_bounces = args.uint_or("--bounces", s.max_bounces, 0, 1024);
  s.rr_depth = args.uint_or("--rr-depth", s.rr_depth, 0, 1024);
  s.paths_in_flight = args.uint_or("--paths", s.paths_in_flight, 1024, 1u << 19);
  s.lighting.environment = args.value_or("--env", "");
  if (auto sky = args.value("--sky")) s.lighting.sky = parse_colour("--sky", *sky);
  if (!s.lighting.environment.empty() && s.lighting.sky.x >= 0.0f) throw Error("--env and --sky exclude each other");
  s.lighting.env_strength = args.float_or("--env-strength", s.lighting.env_strength, 0.0f, 1e30f);
  s.aperture = args.float_or("--aperture", s.aperture, 0.0f, 1e30f);
  s.focus_distance = args.float_or("--focus-distance", s.focus_distance, 1e-30f, 1e30f);
  if (args.value("--focus-on") && args.value("--focus-distance"))
    throw Error("--focus-on and --focus-distance both set the focus: use one");
  if (auto f = args.value("--focus-on")) parse_focus_pixel(*f);  // checked before any work
  return s;
}

void apply_focus_on(const Args& args, const Scene& scene, const Camera& camera, RenderSettings& settings) {
  auto value = args.value("--focus-on");
  if (!value) return;
  const glm::vec2 pixel = parse_focus_pixel(*value);
  if (pixel.x >= float(settings.width) || pixel.y >= float(settings.height))
    throw Error("--focus-on " + *value + " lies outside the " + std::to_string(settings.width) + "x" +
                std::to_string(settings.height) + " image");
  std::optional<float> d = focus_distance_at(scene, camera, settings.width, settings.height, pixel);
  if (!d) throw Error("--focus-on " + *value + ": the ray through that pixel hits nothing to focus on");
  settings.focus_distance = *d;
  say("focus on pixel %s: distance %.6g", value->c_str(), double(*d));
}

}  // namespace vkrt::cli
