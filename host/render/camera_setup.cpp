#include "render/camera_setup.hpp"

#include <algorithm>
#include <cmath>

#include "check.hpp"
#include "scene/instances.hpp"
#include "scene/load_scene.hpp"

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
namespace {

// The camera looking at the box's centre along -view (view: unit, from the
// centre towards the eye) from the nearest distance that fits `points`
// (the box's 8 corners when empty) by the bound above.
Camera fit_camera(const Bounds& bounds, glm::vec3 view, std::span<const glm::vec3> points, float yfov, float aspect) {
  if (!(std::isfinite(aspect) && aspect > 0.0f)) aspect = 1.0f;
  const glm::vec3 world_up(0.0f, 1.0f, 0.0f);
  if (bounds.empty()) return look_at_camera(view, glm::vec3(0.0f), world_up, yfov);
  const glm::vec3 centre = bounds.centre();
  const float size = glm::length(bounds.extent());
  // A distance that moves the eye off the centre also far from the origin,
  // where centre + view would round back to centre.
  const float scale = std::max({1.0f, size, glm::length(centre) * 1e-3f});
  // The orientation look_at_camera will give, to measure the points in.
  const Camera oriented = look_at_camera(centre + view * scale, centre, world_up, yfov);
  const glm::vec3 right = glm::normalize(glm::cross(oriented.forward, oriented.up));
  const float tan_y = std::tan(0.5f * yfov), tan_x = aspect * tan_y;
  float distance = 0.0f;
  auto fit = [&](const glm::vec3& p) {
    const glm::vec3 o = p - centre;
    const float oz = glm::dot(o, -oriented.forward);
    distance = std::max({distance, oz + FRAME_MARGIN * std::abs(glm::dot(o, right)) / tan_x,
                         oz + FRAME_MARGIN * std::abs(glm::dot(o, oriented.up)) / tan_y, oz + 1e-3f * size});
  };
  if (points.empty())
    for (int i = 0; i < 8; ++i)
      fit(glm::vec3((i & 1) ? bounds.hi.x : bounds.lo.x, (i & 2) ? bounds.hi.y : bounds.lo.y,
                    (i & 4) ? bounds.hi.z : bounds.lo.z));
  else
    for (const glm::vec3& p : points) fit(p);
  if (!(distance > 0.0f) || !std::isfinite(distance)) distance = scale;  // a point, or overflow
  // At least a few float steps of the centre's coordinates away from it.
  distance = std::max(distance, glm::length(centre) * 1e-5f);
  return look_at_camera(centre + view * distance, centre, world_up, yfov);
}

}  // namespace

Camera frame_camera(const Bounds& bounds, float yfov, float aspect) {
  const glm::vec3 view = glm::normalize(glm::vec3(0.0f, 0.25f, 1.0f));  // from the front, slightly above
  return fit_camera(bounds, view, {}, yfov, aspect);
}

glm::vec3 auto_view_direction(const Bounds& bounds) {
  constexpr float TURN = 0.6108652f;      // 35 degrees: a three-quarter view
  constexpr float DOWN = 0.3490659f;      // 20 degrees above the centre
  constexpr float DOWN_FLAT = 0.9599311f;  // 55 degrees on a flat model
  const glm::vec3 e = bounds.empty() ? glm::vec3(1.0f) : bounds.extent();
  // glTF's front is +z; x only when the model is clearly thinner along it
  // (a helmet or a head, about as deep as wide, keeps +z).
  const bool front_is_x = e.x < 0.8f * e.z;
  const bool flat = e.y < 0.25f * std::min(e.x, e.z);
  const glm::vec3 front = front_is_x ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
  const glm::vec3 side = front_is_x ? glm::vec3(0, 0, -1) : glm::vec3(1, 0, 0);  // turned towards the viewer's right
  const glm::vec3 horizontal = std::cos(TURN) * front + std::sin(TURN) * side;
  const float down = flat ? DOWN_FLAT : DOWN;
  return glm::normalize(std::cos(down) * horizontal + glm::vec3(0.0f, std::sin(down), 0.0f));
}

Camera auto_camera(const Bounds& bounds, std::span<const glm::vec3> points, float yfov, float aspect) {
  return fit_camera(bounds, auto_view_direction(bounds), points, yfov, aspect);
}

Camera scene_camera(const Scene& scene, uint32_t width, uint32_t height) {
  if (!scene.cameras.empty()) return scene.cameras[0].camera;
  std::vector<glm::vec3> corners;
  return auto_camera(world_bounds(scene), framing_points(scene, corners), DEFAULT_YFOV,
                     float(width) / float(std::max(height, 1u)));
}

std::optional<float> focus_distance_at(const Scene& scene, const Camera& camera, uint32_t width, uint32_t height,
                                       glm::vec2 pixel) {
  const float tan_half = std::tan(0.5f * camera.yfov);
  const glm::dvec3 forward(camera.forward), up(glm::dvec3(camera.up) * double(tan_half));
  const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(camera.up))) * double(tan_half) *
                           (double(width) / double(std::max(height, 1u)));
  const double sx = 2.0 * double(pixel.x) / double(width) - 1.0, sy = 1.0 - 2.0 * double(pixel.y) / double(height);
  const glm::dvec3 o(camera.position), d = forward + sx * right + sy * up;  // forward component 1: t is depth
  double best = INFINITY;
  // Moller-Trumbore in double: a focus distance, not a visibility oracle.
  auto nearest = [&best](std::span<const glm::vec3> triangles, const glm::dvec3& o, const glm::dvec3& d) {
    for (size_t i = 0; i + 2 < triangles.size(); i += 3) {
      const glm::dvec3 a(triangles[i]), b(triangles[i + 1]), c(triangles[i + 2]);
      const glm::dvec3 e1 = b - a, e2 = c - a, q = glm::cross(d, e2);
      const double det = glm::dot(e1, q);
      if (!(std::abs(det) > 0.0)) continue;
      const glm::dvec3 s = o - a;
      const double u = glm::dot(s, q) / det;
      if (!(u >= 0.0 && u <= 1.0)) continue;
      const glm::dvec3 r = glm::cross(s, e1);
      const double v = glm::dot(d, r) / det;
      if (!(v >= 0.0 && u + v <= 1.0)) continue;
      const double t = glm::dot(e2, r) / det;
      if (t > 0.0 && t < best) best = t;
    }
  };
  if (!scene.positions.empty() || !scene.instances) {
    nearest(scene.positions, o, d);
  } else {
    // No flattened form: each instance the ray's line meets (its world box
    // by slabs) in its mesh's space, where t is the same (d not renormalised).
    const InstancedGeometry& g = *scene.instances;
    std::vector<Bounds> boxes(g.meshes.size());
    for (size_t m = 0; m < g.meshes.size(); ++m)
      for (const glm::vec3& p : g.meshes[m]) boxes[m].grow(p);
    for (const MeshInstance& in : g.instances) {
      const Bounds box = instance_world_box(boxes[in.mesh], in.object_to_world);
      if (box.empty()) continue;
      double t0 = 0.0, t1 = best;
      for (int k = 0; k < 3 && t0 <= t1; ++k) {
        const double lo = (double(box.lo[k]) - o[k]) / d[k], hi = (double(box.hi[k]) - o[k]) / d[k];
        if (std::isnan(lo) || std::isnan(hi)) continue;  // parallel to the slab, within it
        t0 = std::max(t0, std::min(lo, hi));
        t1 = std::min(t1, std::max(lo, hi));
      }
      if (!(t0 <= t1)) continue;
      const glm::dmat4 inverse = glm::inverse(in.object_to_world);
      nearest(g.meshes[in.mesh], glm::dvec3(inverse * glm::dvec4(o, 1.0)), glm::dmat3(inverse) * d);
    }
  }
  if (!std::isfinite(best)) return std::nullopt;
  return float(best);
}

gpu::RenderParams make_render_params(const Camera& camera, uint32_t width, uint32_t height, const LightSetup& light,
                                     uint32_t node_count) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.light = light;
  settings.integrator = gpu::INTEGRATOR_DIRECT;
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
  if (s.aperture > 0.0f) {
    // The lens's axes: right and up scaled to the radius (camera.h).
    p.right.w = float(double(s.aperture) / glm::length(glm::dvec3(glm::vec3(p.right))));
    p.up.w = float(double(s.aperture) / glm::length(glm::dvec3(glm::vec3(p.up))));
    float focus = s.focus_distance;
    if (!(focus > 0.0f)) focus = scene_bounds.empty() ? 1.0f : glm::dot(scene_bounds.centre() - camera.position, camera.forward);
    p.focus_distance = focus > 0.0f && std::isfinite(focus) ? focus : 1.0f;
  }
  glm::vec3 towards = s.light.towards_light;
  if (glm::length(towards) == 0.0f) {
    // The default key light: 45 degrees above the view and 50 degrees to
    // its left (a light from the camera flattens a model; one from the
    // side and above shows its shape).
    constexpr float UP = 0.7853982f, LEFT = 0.8726646f;
    towards = std::cos(UP) * (std::cos(LEFT) * -camera.forward + std::sin(LEFT) * -right) + std::sin(UP) * camera.up;
  }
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
