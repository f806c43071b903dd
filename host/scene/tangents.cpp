#include "scene/tangents.hpp"

#include <cmath>

namespace vkrt {
namespace {

bool usable(const glm::dvec3& v) {
  const double len = glm::length(v);
  return len > 0.0 && std::isfinite(len);
}

}  // namespace

glm::dvec3 any_tangent(const glm::dvec3& n) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  return {1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
}

TriangleTangent triangle_tangent(const glm::dvec3 p[3], const glm::dvec2 uv[3], const glm::dvec3& face) {
  const glm::dvec3 nf = usable(face) ? glm::normalize(face) : glm::dvec3(0.0, 0.0, 1.0);
  const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const glm::dvec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
  const double det = d1.x * d2.y - d2.x * d1.y;
  // Solve e1 = d1.x T + d1.y B, e2 = d2.x T + d2.y B for T = dP/du, B = dP/dv.
  const glm::dvec3 t = (e1 * d2.y - e2 * d1.y) / det;
  const glm::dvec3 b = (e2 * d1.x - e1 * d2.x) / det;
  const glm::dvec3 in_plane = t - nf * glm::dot(nf, t);
  if (det == 0.0 || !usable(in_plane) || !std::isfinite(glm::length(b))) return {any_tangent(nf), 1.0};
  // The bitangent cross(n, t) * w must point up the image, along -dP/dv.
  const double w = glm::dot(glm::cross(nf, in_plane), b) > 0.0 ? -1.0 : 1.0;
  return {glm::normalize(in_plane), w};
}

glm::vec4 corner_tangent(const TriangleTangent& tangent, const glm::dvec3& n) {
  const glm::dvec3 t = tangent.t - n * glm::dot(n, tangent.t);
  const glm::dvec3 unit = usable(t) ? glm::normalize(t) : any_tangent(n);
  return glm::vec4(glm::vec3(unit), float(tangent.w));
}

}  // namespace vkrt
