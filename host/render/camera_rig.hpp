// The camera maths of the interactive viewer, without a window: orbit, pan
// and zoom around a pivot, fly and mouse look, framing a box, reset. The
// viewer turns mouse and keys into these calls and restarts its accumulation
// whenever version() moves.
//
// Orientation: forward and up stay unit and orthogonal after every call, and
// orbit/look leave no roll (up lies in the plane of forward and world up +Y,
// on its +Y side; glTF is Y-up). Forward is kept at least kMinPoleAngle away
// from +Y and -Y, where "no roll" has no meaning; a start camera already
// closer (a top view) keeps the horizontal direction of its up there.
#pragma once
#include <cstdint>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vkrt {

class CameraRig {
 public:
  // The closest orbit/look may bring forward to +Y or -Y (radians, 1 degree).
  static constexpr float kMinPoleAngle = 0.017453292f;

  // start: the start camera (the glTF camera, or frame_camera(bounds) as
  // `vkrt render` frames it); bounds: the scene's bounds (may be empty, or a
  // single point).
  CameraRig(const Camera& start, const Bounds& bounds);

  const Camera& camera() const { return camera_; }  // what to render now
  glm::vec3 pivot() const { return pivot_; }        // orbit/zoom centre
  float pivot_distance() const { return distance_; }  // |position - pivot|, > 0
  float scene_scale() const { return scale_; }  // bounds diagonal; 1 when empty or a point

  // Radians, around the pivot: yaw about world up +Y (positive turns the view
  // left, counter-clockwise seen from above), pitch about camera right
  // (positive turns forward towards up, so the camera goes down).
  void orbit(float yaw, float pitch);
  // Moves camera and pivot in the view plane, along camera right (dx) and up
  // (dy), in units of the view height at the pivot distance: dx = 1 moves by
  // 2 * distance * tan(yfov / 2).
  void pan(float dx, float dy);
  // Wheel steps, positive towards the pivot: distance *= 0.85^steps, clamped
  // to [1e-4, 1e3] * scene_scale (never further out of that range than it
  // already is).
  void zoom(float steps);
  // Moves in camera space: x right, y world up, z forward (WASD/QE), at
  // 0.5 * scene_scale per second (x5 when fast) for |move| = 1; a longer move
  // is shortened to 1 so that diagonals are not faster. The pivot moves along.
  void fly(glm::vec3 move, float seconds, bool fast);
  // Turns about the camera position (mouse look in fly mode), with the signs
  // of orbit; the pivot stays in front at the same distance.
  void look(float yaw, float pitch);
  // Keeps the view direction; pivot = bounds centre, distance such that the
  // bounding sphere fits both the vertical and the horizontal field of view
  // of this aspect (width / height; non-finite or <= 0 counts as 1).
  void frame(const Bounds& bounds, float aspect);
  // Exactly the start camera (bit-identical), pivot and distance as at
  // construction.
  void reset();

  // A counter bumped by every call that changes the camera or the pivot.
  uint64_t version() const { return version_; }
  bool changed_since(uint64_t version) const { return version_ != version; }

 private:
  void set(const Camera& camera, glm::vec3 pivot, float distance);

  Camera start_;
  glm::vec3 start_pivot_;
  float start_distance_;
  float scale_;

  Camera camera_;
  glm::vec3 pivot_;
  float distance_;
  uint64_t version_ = 0;
};

}  // namespace vkrt
