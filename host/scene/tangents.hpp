// Tangent frames for normal mapping, in glTF's convention (glTF 2.0
// §3.7.2.1): tangent.xyz unit, bitangent = cross(normal, tangent.xyz) *
// tangent.w with w = +-1, and the bitangent pointing where the normal map's
// green channel points, up the image: towards decreasing v, since glTF's
// texture coordinates start at the image's top-left corner.
#pragma once
#include <glm/glm.hpp>

namespace vkrt {

// A unit vector orthogonal to the unit vector n (Duff et al., "Building an
// Orthonormal Basis, Revisited", JCGT 6(1), 2017).
glm::dvec3 any_tangent(const glm::dvec3& n);

// The tangent of one triangle from its positions and the normal map's
// texture coordinates: the edge/UV-delta formula (Lengyel, "Computing
// Tangent Space Basis Vectors for an Arbitrary Mesh", 2001), T = dP/du, with
// w from the sign of dP/dv against cross(face normal, T). Per triangle, not
// MikkTSpace: corners of one triangle share it, so it is constant across a
// triangle and changes at its edges. `face` is the triangle's (unnormalised)
// geometric normal, in the winding it is emitted with. Degenerate texture
// coordinates (or a degenerate triangle) give any unit tangent orthogonal to
// the face normal and w = 1.
struct TriangleTangent {
  glm::dvec3 t{1.0, 0.0, 0.0};  // unit
  double w = 1.0;
};
TriangleTangent triangle_tangent(const glm::dvec3 p[3], const glm::dvec2 uv[3], const glm::dvec3& face);

// The triangle's tangent for one corner: orthogonalised against the corner's
// unit normal n (Gram-Schmidt), or any unit tangent orthogonal to n where
// the two are parallel.
glm::vec4 corner_tangent(const TriangleTangent& tangent, const glm::dvec3& n);

}  // namespace vkrt
