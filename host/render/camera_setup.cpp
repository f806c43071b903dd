#include "render/camera_setup.hpp"

#include <algorithm>
#include <cmath>

#include "check.hpp"

namespace vkrt {

Camera look_at_camera(glm::vec3 eye, glm::vec3 look_at, glm::vec3 up, float yfov) {
  auto finite = [](glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  if (!finite(eye) || !finite(look_at) || !finite(up)) throw Error("a camera's eye, look-at and up must be finite");
  if (!(yfov > 0.0f && yfov < 3.14159f)) throw Error("a camera's field of view must be in (0, 180) degrees");
  glm::vec3 view = look_at - eye;
  float length = glm::length(view);
  if (!(length > 0.0f) || !std::isfinite(length)) throw Error("a camera's eye and look-at point must differ");
  Camera c;
  c.forward = view / length;
  glm::vec3 ortho = up - glm::dot(up, c.forward) * c.forward;
  // Parallel when what is left is tiny against up itself.
  if (!(glm::length(ortho) > 1e-4f * glm::length(up))) throw Error("a camera's up must not be parallel to its view");
  c.up = glm::normalize(ortho);
  c.position = eye;
  c.yfov = yfov;
  return c;
}

// Worked example of the fit: a unit cube at the origin seen along +z from
// distance d, square image, yfov 90 degrees (tan = 1), margin 1: the near
// corner (0.5, 0.5, 0.5) is at depth d - 0.5 and needs 0.5 <= (d - 0.5) * 1,
// so d >= 1; the far corners need less. In general a corner at offset o
// from the centre, with o_x = o.right, o_y = o.up and o_z = o.view (towards
// the camera), lies at depth d - o_z and is inside when
// |o_x| <= (d - o_z) tan(xfov/2) / margin, likewise for y:
//   d >= o_z + margin |o_x| / tan(xfov/2)  and  d >= o_z + margin |o_y| / tan(yfov/2),
// with tan(xfov/2) = aspect tan(yfov/2). d is the largest such bound over
// the 8 corners, and at least the largest o_z plus a sliver (every corner in
// front of the camera).
Camera frame_camera(const Bounds& bounds, float yfov, float aspect) {
  if (!(std::isfinite(aspect) && aspect > 0.0f)) aspect = 1.0f;
  const glm::vec3 world_up(0.0f, 1.0f, 0.0f);
  const glm::vec3 view = glm::normalize(glm::vec3(0.0f, 0.25f, 1.0f));  // from the front, slightly above
  if (bounds.empty()) return look_at_camera(view, glm::vec3(0.0f), world_up, yfov);
  const glm::vec3 centre = bounds.centre();
  const float size = glm::length(bounds.extent());
  // A distance that moves the eye off the centre also far from the origin,
  // where centre + view would round back to centre.
  const float scale = std::max({1.0f, size, glm::length(centre) * 1e-3f});
  // The orientation look_at_camera will give, to measure the corners in.
  const Camera oriented = look_at_camera(centre + view * scale, centre, world_up, yfov);
  const glm::vec3 right = glm::normalize(glm::cross(oriented.forward, oriented.up));
  const float tan_y = std::tan(0.5f * yfov), tan_x = aspect * tan_y;
  float distance = 0.0f;
  for (int i = 0; i < 8; ++i) {
    glm::vec3 corner((i & 1) ? bounds.hi.x : bounds.lo.x, (i & 2) ? bounds.hi.y : bounds.lo.y,
                     (i & 4) ? bounds.hi.z : bounds.lo.z);
    glm::vec3 o = corner - centre;
    float oz = glm::dot(o, -oriented.forward);
    distance = std::max({distance, oz + FRAME_MARGIN * std::abs(glm::dot(o, right)) / tan_x,
                         oz + FRAME_MARGIN * std::abs(glm::dot(o, oriented.up)) / tan_y, oz + 1e-3f * size});
  }
  if (!(distance > 0.0f) || !std::isfinite(distance)) distance = scale;  // a point, or overflow
  // At least a few float steps of the centre's coordinates away from it.
  distance = std::max(distance, glm::length(centre) * 1e-5f);
  return look_at_camera(centre + view * distance, centre, world_up, yfov);
}

Camera scene_camera(const Scene& scene, uint32_t width, uint32_t height) {
  if (!scene.cameras.empty()) return scene.cameras[0].camera;
  return frame_camera(scene.bounds(), DEFAULT_YFOV, float(width) / float(std::max(height, 1u)));
}

gpu::RenderParams make_render_params(const Camera& camera, uint32_t width, uint32_t height, const LightSetup& light,
                                     uint32_t node_count) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.light = light;
  return make_render_params(camera, settings, Bounds{}, node_count, LightingInfo{});
}

gpu::RenderParams make_render_params(const Camera& camera, const RenderSettings& s, const Bounds& scene_bounds,
                                     uint32_t node_count, const LightingInfo& lighting) {
  gpu::RenderParams p{};
  float tan_half = std::tan(0.5f * camera.yfov);
  float aspect = float(s.width) / float(s.height);
  glm::vec3 right = glm::normalize(glm::cross(camera.forward, camera.up));
  p.origin = glm::vec4(camera.position, 0.0f);
  p.forward = glm::vec4(camera.forward, 0.0f);
  p.right = glm::vec4(right * tan_half * aspect, 0.0f);
  p.up = glm::vec4(camera.up * tan_half, 0.0f);
  glm::vec3 towards = s.light.towards_light;
  if (glm::length(towards) == 0.0f)  // default: from behind the camera, upper left
    towards = -camera.forward + 0.6f * camera.up - 0.4f * right;
  p.light_dir = glm::vec4(glm::normalize(towards), s.light.ambient);
  p.background = glm::vec4(s.light.background, 1.0f);
  p.width = s.width;
  p.height = s.height;
  p.node_count = node_count;
  p.seed = s.seed;
  p.spp = s.spp;
  p.sampler_kind = s.sampler;
  p.filter_kind = s.filter;
  p.ao_samples = s.ao_samples;
  float diagonal = scene_bounds.empty() ? 1.0f : glm::length(scene_bounds.extent());
  p.ao_distance = s.ao_distance > 0.0f ? s.ao_distance : 0.2f * (diagonal > 0.0f ? diagonal : 1.0f);
  p.shadows = s.shadows ? 1u : 0u;
  p.write_aov = s.aovs ? 1u : 0u;
  p.view_mode = s.view_mode;
  // One pixel's angle: the spread of the camera's ray cones (texture LOD).
  p.cone_spread = 2.0f * tan_half / float(s.height);
  p.integrator = s.integrator;
  p.max_bounces = s.integrator == gpu::INTEGRATOR_PATH ? s.max_bounces : 1;
  p.rr_depth = s.rr_depth;
  p.light_count = lighting.light_count;
  p.default_light = lighting.default_light ? 1u : 0u;
  p.env_visible = lighting.env_visible ? 1u : 0u;
  p.env_scale = glm::vec4(lighting.env_scale, 0.0f);
  p.emitters = lighting.emitters;
  p.environment = lighting.environment;
  return p;
}

}  // namespace vkrt
