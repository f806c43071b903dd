// Scripted camera motion for benchmarks and tests: a built-in orbit, or keys
// from a JSON file, sampled at s in [0, 1] or as frame i of n.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vkrt {

struct CameraKey {
  glm::vec3 position{0.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float yfov = 0.0f;  // radians; 0: keep the start camera's
};

// A path is relative to the start camera passed to at() and frame(): the
// orbit turns that camera, and keys without yfov_deg take its yfov. The
// `start` of orbit() and load() is not stored (both take it so that a path
// is always made for a camera; pass the same one to at()).
class CameraPath {
 public:
  // A built-in orbit: one full turn around `pivot` at the start camera's
  // distance and elevation, ending where it began. The start camera is turned
  // rigidly about the vertical (+Y) axis through the pivot, so s = 0 is the
  // start camera, and a camera looking at the pivot keeps looking at it.
  static CameraPath orbit(const Camera& start, glm::vec3 pivot);

  // A JSON file:
  //   {"keys": [{"position": [x, y, z], "target": [x, y, z], "up": [0, 1, 0], "yfov_deg": 45}, ...]}
  // up and yfov_deg optional (default +Y and the start camera's yfov); at
  // least 2 keys. Malformed input throws vkrt::Error naming the file, the key
  // and the problem: unreadable file, invalid JSON, missing field, wrong type,
  // unknown field, non-finite number (also one too large for a float),
  // position == target, up parallel to the view direction (or zero), yfov_deg
  // outside (0, 180), fewer than 2 keys.
  static CameraPath load(const std::string& path, const Camera& start);

  // The camera at s in [0, 1] (clamped; NaN counts as 0). Keys: evenly spaced
  // in s, position, target, up and yfov piecewise linear between them, up
  // re-orthogonalised. The orbit: uniform angle. forward/up unit and orthogonal.
  Camera at(float s, const Camera& start) const;

  // Frame i of `frames` (frames >= 1): s = i / (frames - 1), or 0 for a single frame.
  Camera frame(uint32_t i, uint32_t frames, const Camera& start) const;

  const std::vector<CameraKey>& keys() const { return keys_; }  // empty for the orbit

 private:
  Camera orbit_at(float s, const Camera& start) const;
  Camera keys_at(float s, const Camera& start) const;

  std::optional<glm::vec3> orbit_pivot_;  // set for the built-in orbit
  std::vector<CameraKey> keys_;           // at least 2 otherwise
};

}  // namespace vkrt
