// Camera choice (from the scene, or framed automatically) and the render
// pass's parameters.
#pragma once
#include <cstdint>

#include "render/lighting_data.hpp"
#include "render/render_settings.hpp"
#include "render_push.h"
#include "scene/scene.hpp"

namespace vkrt {

inline constexpr float DEFAULT_YFOV = 0.7853982f;  // 45 degrees
// Automatic framing leaves this share of the image's half-width and
// half-height free around the box: its projection fits in 1 / 1.05 of them.
inline constexpr float FRAME_MARGIN = 1.05f;

// A camera at `eye` looking at `look_at`, its up the part of `up`
// orthogonal to the view. Throws vkrt::Error when the eye is the look-at
// point, when `up` is parallel to the view, or when a value is not finite.
Camera look_at_camera(glm::vec3 eye, glm::vec3 look_at, glm::vec3 up, float yfov);

// A camera that sees the whole box in a width/height = aspect image: it
// looks at the box's centre from the +z side, slightly above (along
// (0, 0.25, 1)), from the nearest distance at which all 8 corners project
// inside both the horizontal and the vertical field of view, with the
// margin FRAME_MARGIN. Built by look_at_camera from the centre, so that
// `--eye` and `--look-at` with the printed values give the same camera bit
// for bit.
Camera frame_camera(const Bounds& bounds, float yfov = DEFAULT_YFOV, float aspect = 1.0f);

// The scene's first camera if it has one, else frame_camera(scene bounds,
// DEFAULT_YFOV, width / height).
Camera scene_camera(const Scene& scene, uint32_t width, uint32_t height);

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
