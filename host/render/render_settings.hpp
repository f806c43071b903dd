// What a render is asked to do: image size, samples, sampler, filter,
// lighting and outputs. Turned into the GPU's RenderParams by
// make_render_params (camera_setup.hpp). The defaults here are the one
// definition `vkrt render`, `vkrt view` and the library use.
#pragma once
#include <cstdint>
#include <string>

#include "filter.h"
#include "render_push.h"
#include "wavefront.h"
#include "sampling.h"
#include "scene/scene.hpp"

namespace vkrt {

// Parses "random", "stratified", "r2", "sobol"; throws vkrt::Error otherwise.
uint32_t parse_sampler(const std::string& name);
std::string sampler_name(uint32_t sampler);
// Parses "box", "tent", "gaussian".
uint32_t parse_filter(const std::string& name);
std::string filter_name(uint32_t filter);
// Parses "shaded", "base-colour", "normals", "primitive", "depth",
// "heat-nodes", "heat-triangles", "bvh-depth" (VIEW_*).
uint32_t parse_view_mode(const std::string& name);
std::string view_mode_name(uint32_t mode);
std::string all_view_mode_names();  // comma-separated, in VIEW_* order

struct LightSetup {
  glm::vec3 towards_light{0.0f};  // zero: a default relative to the camera
  float ambient = 0.2f;
  glm::vec3 background{0.05f, 0.05f, 0.08f};
  bool operator==(const LightSetup&) const = default;
};

// What lights a scene beyond its own lights (docs/rendering.md "Lights").
struct LightingOptions {
  std::string environment;       // --env FILE (.exr, .hdr, .pfm): an equirectangular map
  glm::vec3 sky{-1.0f};          // --sky R,G,B: a constant sky; negative: none given
  float env_strength = 1.0f;     // --env-strength: scales the map or the sky
  bool operator==(const LightingOptions&) const = default;
};

// Parses "direct", "path".
uint32_t parse_integrator(const std::string& name);
std::string integrator_name(uint32_t integrator);

struct RenderSettings {
  uint32_t width = 512;
  uint32_t height = 512;
  uint32_t spp = 16;
  uint32_t sampler = gpu::SAMPLER_SOBOL;
  uint32_t filter = gpu::FILTER_GAUSSIAN;
  uint32_t seed = 1;
  uint32_t ao_samples = 0;   // ambient-occlusion rays per camera sample
  float ao_distance = 0;     // <= 0: 0.2 x the scene's bounding-box diagonal
  bool shadows = true;
  bool aovs = false;         // also write the pixel-centre AOVs
  uint32_t view_mode = gpu::VIEW_SHADED;
  // path by default: on the built-in Cornell box at 512x512 and 16 spp it
  // takes 2.6x the direct integrator's time (6.2 s against 2.4 s on
  // lavapipe, 2 cores) for a quarter of its error against a converged
  // image (FLIP 0.090 against 0.368: direct leaves the ceiling black);
  // rendering-benchmarks.md, "The default look".
  uint32_t integrator = gpu::INTEGRATOR_PATH;
  uint32_t max_bounces = 8;      // path: BSDF bounces after the camera ray
  uint32_t rr_depth = 3;         // path: Russian roulette from this bounce on
  LightingOptions lighting;
  LightSetup light;
  // The thin lens (camera.h): its radius in scene units (0: a pinhole) and
  // the depth along the view that is sharp (0: the scene's centre's).
  float aperture = 0.0f;
  float focus_distance = 0.0f;
  // The renderer's paths in flight (its queues' capacity, wavefront.h):
  // the headless render's tiles and the viewer's frames are split into
  // calls of at most this many camera samples.
  uint32_t paths_in_flight = gpu::WAVEFRONT_DEFAULT_PATHS;
  bool operator==(const RenderSettings&) const = default;
};

}  // namespace vkrt
