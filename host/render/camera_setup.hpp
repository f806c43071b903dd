// Camera choice (from the scene, or framed automatically) and the render
// pass's parameters.
#pragma once
#include <cstdint>

#include "render/lighting_data.hpp"
#include "render/render_settings.hpp"
#include "render_push.h"
#include "scene/scene.hpp"

namespace vkrt {

// A camera that sees the whole box: looking at its centre from the +z side,
// slightly above, at a distance that fits the bounding sphere in the view.
Camera frame_camera(const Bounds& bounds, float yfov = 0.7854f);

// The scene's camera if it has one, else frame_camera(scene bounds).
Camera scene_camera(const Scene& scene);

// Pinhole camera and light of a width x height image, the other settings
// RenderSettings' defaults.
gpu::RenderParams make_render_params(const Camera& camera, uint32_t width, uint32_t height, const LightSetup& light,
                                     uint32_t node_count);

// The same with every setting; `scene_bounds` gives the default AO distance.
// `lighting`: the scene's lights as uploaded (GpuShading::lighting,
// ShadingData::lighting.info).
gpu::RenderParams make_render_params(const Camera& camera, const RenderSettings& settings, const Bounds& scene_bounds,
                                     uint32_t node_count, const LightingInfo& lighting);

}  // namespace vkrt
