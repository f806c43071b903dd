// World-space triangles of mesh primitives. glTF 2.0 §3.7.2 "Meshes",
// §3.7.2.1 "Overview" (attributes, topology types, winding under mirroring).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "scene/gltf_accessor.hpp"

namespace vkrt::gltf {
namespace {

// HARD_CASES.md: triangles with |x| >= 1.8e18 (or NaN/inf) are rejected at
// load so BVH bounds and Morton normalisation stay finite.
constexpr double kHuge = 1.8e18;

// An instance's transform for positions and for normals (inverse transpose).
// A negative determinant mirrors the mesh, which flips its winding
// (§3.7.2.1): swapping two vertices keeps front faces counter-clockwise.
struct Transform {
  glm::dmat4 m;
  glm::dmat3 normal;
  bool flip = false;
};

Transform make_transform(const glm::dmat4& world) {
  const glm::dmat3 linear(world);
  return {world, glm::transpose(glm::inverse(linear)), glm::determinant(linear) < 0.0};
}

// Vertex ids, three per triangle, for a triangle topology (§3.7.2.1
// "Topology Types").
std::vector<uint32_t> assemble(int mode, const std::vector<uint32_t>& v) {
  std::vector<uint32_t> t;
  const size_t n = v.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    t.assign(v.begin(), v.begin() + std::ptrdiff_t(n / 3 * 3));
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    // p_i = {v_i, v_(i + 1 + i%2), v_(i + 2 - i%2)}: odd triangles swap two
    // vertices so every triangle keeps the first one's winding.
    for (size_t i = 0; i + 2 < n; ++i) t.insert(t.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    // p_i = {v_(i + 1), v_(i + 2), v_0}
    for (size_t i = 0; i + 2 < n; ++i) t.insert(t.end(), {v[i + 1], v[i + 2], v[0]});
  }
  return t;
}

int attribute(const tinygltf::Primitive& p, const char* name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

// One primitive's vertex attributes, read and checked.
struct Vertices {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> texcoords;
};

// §3.7.2.1: all attribute accessors of a primitive have the same count.
void check_count(const Source& src, int accessor, const std::string& role, size_t count,
                 size_t vertices) {
  if (count != vertices)
    src.fail("accessor " + std::to_string(accessor) + " (" + role + ") has " +
             std::to_string(count) + " elements, but POSITION has " + std::to_string(vertices));
}

Vertices read_vertices(const Source& src, const tinygltf::Primitive& p, const std::string& where) {
  Vertices v;
  v.positions = read_vec3(src, attribute(p, "POSITION"), "POSITION of " + where);
  if (const int a = attribute(p, "NORMAL"); a >= 0) {
    v.normals = read_vec3(src, a, "NORMAL of " + where);
    check_count(src, a, "NORMAL of " + where, v.normals.size(), v.positions.size());
  }
  if (const int a = attribute(p, "TEXCOORD_0"); a >= 0) {
    v.texcoords = read_texcoords(src, a, "TEXCOORD_0 of " + where);
    check_count(src, a, "TEXCOORD_0 of " + where, v.texcoords.size(), v.positions.size());
  }
  return v;
}

// The primitive's vertex ids: its index accessor, or 0, 1, 2, ... without one.
std::vector<uint32_t> vertex_ids(const Source& src, const tinygltf::Primitive& p,
                                 const std::string& where, size_t vertices) {
  if (p.indices < 0) {
    if (vertices > UINT32_MAX) src.fail(where + " has more than 2^32 vertices");
    std::vector<uint32_t> ids(vertices);
    std::iota(ids.begin(), ids.end(), 0u);
    return ids;
  }
  const std::string role = "indices of " + where;
  std::vector<uint32_t> ids = read_indices(src, p.indices, role);
  for (size_t i = 0; i < ids.size(); ++i)
    if (ids[i] >= vertices)
      src.fail("accessor " + std::to_string(p.indices) + " (" + role + ") element " +
               std::to_string(i) + " is index " + std::to_string(ids[i]) +
               ", beyond the vertex count " + std::to_string(vertices) + " of POSITION");
  return ids;
}

uint32_t material_for(const Source& src, const tinygltf::Primitive& p, const std::string& where,
                      Builder& out) {
  if (p.material < 0) {  // glTF 2.0 §3.9 "Default Material": white
    if (out.default_material < 0) {
      out.default_material = int32_t(out.scene.materials.size());
      out.scene.materials.push_back(Material{});
      out.material_used.push_back(false);
    }
    return uint32_t(out.default_material);
  }
  if (size_t(p.material) >= src.model.materials.size())
    src.fail(where + " refers to missing material " + std::to_string(p.material) +
             ": the file has " + std::to_string(src.model.materials.size()) + " materials");
  return uint32_t(p.material);
}

bool in_range(const glm::dvec3& p) {
  return std::abs(p.x) < kHuge && std::abs(p.y) < kHuge && std::abs(p.z) < kHuge;  // false for NaN
}

// Unit world normal; the face normal where the transformed one is degenerate.
glm::vec3 world_normal(const Transform& xf, const glm::vec3& n, const glm::dvec3& face) {
  const glm::dvec3 w = xf.normal * glm::dvec3(n);
  const double len = glm::length(w);
  if (len > 0.0 && std::isfinite(len)) return glm::vec3(w / len);
  const double face_len = glm::length(face);
  if (face_len > 0.0 && std::isfinite(face_len)) return glm::vec3(face / face_len);
  return {0.0f, 0.0f, 1.0f};
}

// Appends the triangles `tri` (vertex ids), dropping non-finite ones.
void emit(const Vertices& v, const std::vector<uint32_t>& tri, const Transform& xf,
          uint32_t material, Builder& out) {
  Scene& s = out.scene;
  const bool has_normals = !v.normals.empty(), has_texcoords = !v.texcoords.empty();
  for (size_t t = 0; t + 2 < tri.size(); t += 3) {
    uint32_t id[3] = {tri[t], tri[t + 1], tri[t + 2]};
    if (xf.flip) std::swap(id[1], id[2]);
    glm::dvec3 p[3];
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      p[k] = glm::dvec3(xf.m * glm::dvec4(glm::dvec3(v.positions[id[k]]), 1.0));
      ok = ok && in_range(p[k]);
    }
    if (!ok) {
      ++s.dropped_nonfinite;
      continue;
    }
    for (const auto& q : p) s.positions.push_back(glm::vec3(q));
    s.material_ids.push_back(material);
    out.material_used[material] = true;
    // Normals: zero for triangles without them (shading then uses the
    // geometric normal), dropped when no triangle has any. Texture
    // coordinates are kept only while every emitted triangle has them.
    if (!has_texcoords && out.all_have_texcoords) out.all_have_texcoords = false, s.texcoords = {};
    const glm::dvec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
    out.any_normals = out.any_normals || has_normals;
    for (int k = 0; k < 3; ++k) s.normals.push_back(has_normals ? world_normal(xf, v.normals[id[k]], face) : glm::vec3(0.0f));
    for (int k = 0; k < 3 && out.all_have_texcoords; ++k) s.texcoords.push_back(v.texcoords[id[k]]);
  }
}

void append_primitive(const Source& src, int mesh, int index, const Transform& xf, Builder& out) {
  const auto& p = src.model.meshes[size_t(mesh)].primitives[size_t(index)];
  const std::string where = primitive_label(src.model, mesh, index);
  switch (p.mode) {
    case TINYGLTF_MODE_POINTS:
    case TINYGLTF_MODE_LINE:
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP:
      ++out.scene.skipped_points_lines;
      return;
    case TINYGLTF_MODE_TRIANGLES:
    case TINYGLTF_MODE_TRIANGLE_STRIP:
    case TINYGLTF_MODE_TRIANGLE_FAN:
      break;
    default:
      src.fail(where + " has mode " + std::to_string(p.mode) +
               ", not a glTF primitive mode (0 to 6)");
  }
  // §3.7.2.1: a primitive without POSITION is not rendered.
  if (attribute(p, "POSITION") < 0) return;
  const uint32_t material = material_for(src, p, where, out);
  const Vertices v = read_vertices(src, p, where);
  emit(v, assemble(p.mode, vertex_ids(src, p, where, v.positions.size())), xf, material, out);
}

}  // namespace

void append_mesh(const Source& src, int mesh, const glm::dmat4& world, Builder& out) {
  const Transform xf = make_transform(world);
  const auto& primitives = src.model.meshes[size_t(mesh)].primitives;
  for (size_t i = 0; i < primitives.size(); ++i) append_primitive(src, mesh, int(i), xf, out);
}

}  // namespace vkrt::gltf
