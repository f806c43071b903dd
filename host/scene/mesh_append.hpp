// Appending one triangle to a Scene under the loaders' shared rules (not a
// public header: gltf_primitive.cpp applies the same rule inline).
#pragma once
#include <cmath>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vkrt {

// Coordinates at or beyond this magnitude (or NaN) drop their triangle:
// products of two such coordinates would overflow float.
inline constexpr double kHugeCoordinate = 1.8e18;

inline bool coordinate_in_range(const glm::dvec3& p) {
  return std::abs(p.x) < kHugeCoordinate && std::abs(p.y) < kHugeCoordinate && std::abs(p.z) < kHugeCoordinate;
}

// Appends the triangle (a, b, c) with `material`, or counts it in
// dropped_nonfinite and returns false.
inline bool append_triangle(Scene& s, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                            uint32_t material) {
  if (!coordinate_in_range(a) || !coordinate_in_range(b) || !coordinate_in_range(c)) {
    ++s.dropped_nonfinite;
    return false;
  }
  s.positions.push_back(glm::vec3(a));
  s.positions.push_back(glm::vec3(b));
  s.positions.push_back(glm::vec3(c));
  s.material_ids.push_back(material);
  return true;
}

// The default material of OBJ and PLY files: white, dielectric, rough.
inline Material mesh_file_default_material() {
  Material m;
  m.metallic = 0.0f;
  m.roughness = 1.0f;
  return m;
}

}  // namespace vkrt
