#include "render/camera_rig.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "check.hpp"

namespace vkrt {
namespace {

const glm::vec3 kWorldUp{0.0f, 1.0f, 0.0f};
constexpr float kHalfPi = 1.5707963f;
// The largest |elevation| of forward above the horizon that orbit/look allow.
constexpr float kMaxElevation = kHalfPi - CameraRig::kMinPoleAngle;

constexpr float kZoomFactor = 0.85f;  // distance factor of one wheel step
constexpr float kMinDistance = 1e-4f;  // zoom range, in scene_scale
constexpr float kMaxDistance = 1e3f;
constexpr float kFlySpeed = 0.5f;  // scene_scale per second
constexpr float kFastFactor = 5.0f;
constexpr float kFrameMargin = 1.05f;  // as frame_camera

bool finite(float a, float b = 0.0f) { return std::isfinite(a) && std::isfinite(b); }

float diagonal_or_one(const Bounds& bounds) {
  if (bounds.empty()) return 1.0f;
  float d = glm::length(bounds.extent());
  return std::isfinite(d) && d > 0.0f ? d : 1.0f;
}

glm::vec3 centre_or_origin(const Bounds& bounds) { return bounds.empty() ? glm::vec3(0.0f) : bounds.centre(); }

// Bitwise equality: reset() must give the start camera bit for bit, so
// 0.0 and -0.0 differ here.
template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}
static_assert(sizeof(Camera) == 10 * sizeof(float), "Camera has padding: same_bits would compare it");

glm::vec3 camera_right(const Camera& c) { return glm::normalize(glm::cross(c.forward, c.up)); }

// ---- orientation as heading and elevation ----------------------------------
//
// A camera without roll is fully described by the horizontal unit direction
// it faces (heading h) and the elevation e of forward above the horizon:
//   forward = cos(e) h + sin(e) Y,   up = cos(e) Y - sin(e) h,
// an orthonormal pair for every e, also at the poles, where up = +-h. Yaw
// turns h about Y, pitch adds to e; orbit and look rebuild the camera from
// (h, e), so no roll and no drift away from orthonormality can build up.
struct Heading {
  glm::vec3 dir;    // horizontal, unit
  float elevation;  // radians, in [-pi/2, pi/2]
};

Heading heading_of(const Camera& c) {
  glm::vec3 flat(c.forward.x, 0.0f, c.forward.z);
  float flat_length = glm::length(flat);
  float elevation = std::atan2(c.forward.y, flat_length);  // well conditioned near the poles, unlike asin
  if (std::abs(elevation) <= kMaxElevation) return {flat / flat_length, elevation};
  // Within the clamp of a pole (only a start camera gets there, e.g. a top
  // view): forward's horizontal part is tiny or zero and says nothing, but up
  // is nearly horizontal and gives the heading. Looking down, up points where
  // forward goes when pitched up (h = up at e = -pi/2); looking up, the other way.
  glm::vec3 up_flat(c.up.x, 0.0f, c.up.z);
  float up_length = glm::length(up_flat);
  glm::vec3 dir = up_length > 0.0f ? up_flat / up_length : glm::vec3(0.0f, 0.0f, -1.0f);
  return {c.forward.y < 0.0f ? dir : -dir, elevation};
}

// Why the pitch clamp: the no-roll up is world up made orthogonal to
// forward, of length cos(e) before normalising. It vanishes at the poles and
// swings about with tiny mouse moves near them; past a pole the camera would
// turn upside down. Keeping |e| <= pi/2 - 1 degree avoids all three. A start
// camera already beyond the limit may stay there or move back, never further.
float clamped_elevation(float elevation, float pitch) {
  float lo = std::min(elevation, -kMaxElevation);
  float hi = std::max(elevation, kMaxElevation);
  return std::clamp(elevation + pitch, lo, hi);
}

Heading turned(Heading h, float yaw, float pitch) {
  // Rotation about +Y by yaw (right-handed: -Z turns towards -X).
  float c = std::cos(yaw), s = std::sin(yaw);
  h.dir = glm::normalize(glm::vec3(c * h.dir.x + s * h.dir.z, 0.0f, c * h.dir.z - s * h.dir.x));
  h.elevation = clamped_elevation(h.elevation, pitch);
  return h;
}

void orient(Camera& camera, const Heading& h) {
  float ce = std::cos(h.elevation), se = std::sin(h.elevation);
  camera.forward = glm::normalize(ce * h.dir + se * kWorldUp);
  camera.up = glm::normalize(ce * kWorldUp - se * h.dir);
}

// ---- framing -----------------------------------------------------------------
//
// A sphere of radius r at distance d subtends a half angle asin(r / d). It fits
// a field of view f when asin(r / d) <= f / 2, i.e. d >= r / sin(f / 2). The
// horizontal fov follows from the vertical one and the aspect through the
// image plane at distance 1: tan(xfov / 2) = aspect * tan(yfov / 2). Fitting
// the narrower of the two fits both.
float framing_distance(float radius, float yfov, float aspect) {
  if (!(std::isfinite(aspect) && aspect > 0.0f)) aspect = 1.0f;  // a zero-size window
  float xfov = 2.0f * std::atan(aspect * std::tan(0.5f * yfov));
  float half = 0.5f * std::min(yfov, xfov);
  return radius / std::max(std::sin(half), 1e-6f) * kFrameMargin;
}

}  // namespace

CameraRig::CameraRig(const Camera& start, const Bounds& bounds)
    : start_(start), scale_(diagonal_or_one(bounds)), camera_(start) {
  CHECK_MSG(std::abs(glm::length(start.forward) - 1.0f) < 1e-3f && std::abs(glm::length(start.up) - 1.0f) < 1e-3f &&
                std::abs(glm::dot(start.forward, start.up)) < 1e-3f,
            "the start camera needs a unit forward and a unit up orthogonal to it");
  // The pivot: the point of the view ray closest to the scene centre (the
  // centre itself for frame_camera). A camera looking away from the scene,
  // or standing at its centre, gets a pivot scene_scale ahead instead.
  float along = glm::dot(centre_or_origin(bounds) - start.position, start.forward);
  start_distance_ = std::isfinite(along) && along > 1e-3f * scale_ ? along : scale_;
  start_pivot_ = start.position + start.forward * start_distance_;
  pivot_ = start_pivot_;
  distance_ = start_distance_;
}

void CameraRig::set(const Camera& camera, glm::vec3 pivot, float distance) {
  if (same_bits(camera, camera_) && same_bits(pivot, pivot_) && same_bits(distance, distance_)) return;
  camera_ = camera;
  pivot_ = pivot;
  distance_ = distance;
  ++version_;
}

void CameraRig::orbit(float yaw, float pitch) {
  if (!finite(yaw, pitch) || (yaw == 0.0f && pitch == 0.0f)) return;
  Camera c = camera_;
  orient(c, turned(heading_of(c), yaw, pitch));
  c.position = pivot_ - c.forward * distance_;
  set(c, pivot_, distance_);
}

void CameraRig::look(float yaw, float pitch) {
  if (!finite(yaw, pitch) || (yaw == 0.0f && pitch == 0.0f)) return;
  Camera c = camera_;
  orient(c, turned(heading_of(c), yaw, pitch));
  set(c, c.position + c.forward * distance_, distance_);
}

void CameraRig::pan(float dx, float dy) {
  if (!finite(dx, dy)) return;
  // The view plane at the pivot is 2 d tan(yfov / 2) high.
  float height = 2.0f * distance_ * std::tan(0.5f * camera_.yfov);
  glm::vec3 offset = (camera_right(camera_) * dx + camera_.up * dy) * height;
  Camera c = camera_;
  c.position += offset;
  set(c, pivot_ + offset, distance_);
}

void CameraRig::zoom(float steps) {
  if (!finite(steps)) return;
  // The clamp keeps the camera off the pivot (where forward would be lost)
  // and out of float trouble far away; a distance already outside the range
  // (a far glTF camera) may only move back towards it.
  float lo = std::min(kMinDistance * scale_, distance_);
  float hi = std::max(kMaxDistance * scale_, distance_);
  float distance = std::clamp(distance_ * std::pow(kZoomFactor, steps), lo, hi);
  Camera c = camera_;
  c.position = pivot_ - c.forward * distance;
  set(c, pivot_, distance);
}

void CameraRig::fly(glm::vec3 move, float seconds, bool fast) {
  if (!finite(move.x, move.y) || !finite(move.z, seconds)) return;
  float length = glm::length(move);
  if (length > 1.0f) move /= length;
  float speed = kFlySpeed * scale_ * (fast ? kFastFactor : 1.0f);
  glm::vec3 step = (camera_right(camera_) * move.x + kWorldUp * move.y + camera_.forward * move.z) * speed * seconds;
  Camera c = camera_;
  c.position += step;
  set(c, pivot_ + step, distance_);
}

void CameraRig::frame(const Bounds& bounds, float aspect) {
  // A point or an empty box has no radius; frame it as a ball of the scene's size.
  float radius = bounds.empty() ? 0.0f : 0.5f * glm::length(bounds.extent());
  if (!(std::isfinite(radius) && radius > 0.0f)) radius = 0.5f * scale_;
  glm::vec3 pivot = centre_or_origin(bounds);
  float distance = framing_distance(radius, camera_.yfov, aspect);
  Camera c = camera_;
  c.position = pivot - c.forward * distance;
  set(c, pivot, distance);
}

void CameraRig::reset() { set(start_, start_pivot_, start_distance_); }

}  // namespace vkrt
