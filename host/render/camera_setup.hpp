// Camera choice (from the scene, or framed automatically) and the render
// pass's parameters.
#pragma once
#include <cstdint>
#include <optional>
#include <span>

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

// The automatic view of a model (a file without a camera, `--camera auto`,
// the viewer's F key): chosen by the model's shape, not always from +z.
//   - The front is +z (glTF's), or +x when the box is clearly thinner
//     along x (under 0.8 of its z extent: a figure facing +x, a relief
//     in the yz plane).
//   - A three-quarter view: turned 35 degrees from the front about the
//     vertical, looking down 20 degrees; 55 degrees down on a flat model
//     (its height under a quarter of its other extents: terrain, a plan).
//   - Distance: the nearest at which every point (the model's vertices;
//     the box's corners when none are given) projects inside both fields
//     of view with the margin FRAME_MARGIN, so the model fills the frame
//     by its projected outline, not its bounding box or sphere.
// It looks at the box's centre with world up +y through look_at_camera,
// so the printed eye, look-at and fov give the same camera.
glm::vec3 auto_view_direction(const Bounds& bounds);  // unit, from the centre towards the eye
Camera auto_camera(const Bounds& bounds, std::span<const glm::vec3> points, float yfov = DEFAULT_YFOV,
                   float aspect = 1.0f);

// The scene's first camera if it has one, else auto_camera(scene bounds,
// its vertices, DEFAULT_YFOV, width / height).
Camera scene_camera(const Scene& scene, uint32_t width, uint32_t height);

// The depth along the camera's view of the nearest triangle that the
// pinhole ray through `pixel` (image position, pixels from the top left)
// hits, in double precision over every triangle; nullopt on a miss. The
// focus distance of `--focus-on X,Y`.
std::optional<float> focus_distance_at(const Scene& scene, const Camera& camera, uint32_t width, uint32_t height,
                                       glm::vec2 pixel);

// Pinhole camera and light of a width x height image, the direct
// integrator, the other settings RenderSettings' defaults.
gpu::RenderParams make_render_params(const Camera& camera, uint32_t width, uint32_t height, const LightSetup& light,
                                     uint32_t node_count);

// The same with every setting; `scene_bounds` gives the default AO distance.
// `lighting`: the scene's lights as uploaded (GpuShading::lighting,
// ShadingData::lighting.info).
gpu::RenderParams make_render_params(const Camera& camera, const RenderSettings& settings, const Bounds& scene_bounds,
                                     uint32_t node_count, const LightingInfo& lighting);

}  // namespace vkrt
