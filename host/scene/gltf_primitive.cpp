// World-space triangles of mesh primitives and their corners' attributes.
// glTF 2.0 §3.7.2 "Meshes": §3.7.2.1 "Overview" (attributes, topology
// types, winding under mirroring, tangents), §3.7.2.2 "Morph Targets".
#include <algorithm>
#include <cmath>
#include <numeric>

#include "scene/gltf_accessor.hpp"
#include "scene/mesh_append.hpp"
#include "scene/tangents.hpp"

namespace vkrt::gltf {
namespace {

// HARD_CASES.md: triangles with |x| >= 1.8e18 (or NaN/inf) are rejected at
// load so BVH bounds and Morton normalisation stay finite.
constexpr double kHuge = kHugeCoordinate;  // mesh_append.hpp

// An instance's transform for positions, tangents (its linear part) and
// normals (inverse transpose). A negative determinant mirrors the mesh,
// which flips its winding (§3.7.2.1): swapping two vertices keeps front
// faces counter-clockwise. It also flips the handedness of tangent frames:
// for a linear map L, cross(L^-T n, L t) = det(L) L^-T cross(n, t), so the
// bitangent cross(n', t') w' stays L (cross(n, t) w) only with w' = w sign(det L).
struct Transform {
  glm::dmat4 m;
  glm::dmat3 linear;
  glm::dmat3 normal;
  bool flip = false;
};

Transform make_transform(const glm::dmat4& world) {
  const glm::dmat3 linear(world);
  return {world, linear, glm::transpose(glm::inverse(linear)), glm::determinant(linear) < 0.0};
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

int attribute(const std::map<std::string, int>& attributes, const char* name) {
  const auto it = attributes.find(name);
  return it == attributes.end() ? -1 : it->second;
}

// What one primitive's corners need, from the scene's needs and its material.
struct Wants {
  bool uv[2] = {false, false};  // read TEXCOORD_0 / TEXCOORD_1
  bool tangents = false;        // read TANGENT (needs NORMAL too: §3.7.2.1)
  bool colors = false;
  int normal_map_set = -1;      // the material's normal map reads this set: generate tangents
};

// One primitive's vertex attributes, read and checked; positions, normals
// and tangents in double, as morph targets and skins move them.
struct Vertices {
  std::vector<glm::dvec3> positions, normals;
  std::vector<glm::dvec4> tangents;
  std::vector<glm::vec4> colors;
  std::vector<glm::vec2> uv[2];
};

std::vector<glm::dvec3> to_double(const std::vector<glm::vec3>& v) { return {v.begin(), v.end()}; }
std::vector<glm::dvec4> to_double(const std::vector<glm::vec4>& v) { return {v.begin(), v.end()}; }

// §3.7.2.1: all attribute accessors of a primitive have the same count.
void check_count(const Source& src, int accessor, const std::string& role, size_t count,
                 size_t vertices) {
  if (count != vertices)
    src.fail("accessor " + std::to_string(accessor) + " (" + role + ") has " +
             std::to_string(count) + " elements, but POSITION has " + std::to_string(vertices));
}

// §3.7.2.2: attributes += sum of weight * target delta, for POSITION, NORMAL
// and TANGENT (xyz), in double, targets in order; TEXCOORD_n and COLOR_n
// targets are not applied (counted for the load summary).
void apply_targets(const Source& src, const tinygltf::Primitive& p, const std::string& where,
                   const MorphWeights& weights, Vertices& v, bool& unapplied) {
  if (p.targets.empty() || weights.values.empty()) return;
  if (weights.values.size() != p.targets.size())
    src.fail(where + " has " + std::to_string(p.targets.size()) + " morph targets, but " + weights.from +
             " has " + std::to_string(weights.values.size()) + " weights");
  for (size_t t = 0; t < p.targets.size(); ++t) {
    const double w = weights.values[t];
    if (w == 0.0) continue;
    const std::string target = "morph target " + std::to_string(t) + " of " + where;
    for (const auto& entry : p.targets[t]) {
      // Not a structured binding: the lambda below captures these, which
      // clang before 16 refuses (the sanitizer build uses clang 14).
      const std::string& name = entry.first;
      const int accessor = entry.second;
      const std::string role = name + " of " + target;
      auto add = [&](Semantic semantic, bool present, auto apply) {
        if (!present) src.fail(target + " has " + name + ", but the primitive has none");
        const std::vector<glm::vec3> d = read_vec3(src, accessor, semantic, role);
        check_count(src, accessor, role, d.size(), v.positions.size());
        for (size_t i = 0; i < d.size(); ++i) apply(i, w * glm::dvec3(d[i]));
      };
      if (name == "POSITION") {
        add(Semantic::TargetPosition, true, [&](size_t i, glm::dvec3 d) { v.positions[i] += d; });
      } else if (name == "NORMAL") {
        add(Semantic::TargetNormal, attribute(p.attributes, "NORMAL") >= 0,
            [&](size_t i, glm::dvec3 d) { v.normals[i] += d; });
      } else if (name == "TANGENT") {
        const bool present = attribute(p.attributes, "TANGENT") >= 0;
        if (!present || !v.tangents.empty())  // tangents are read only when a normal map needs them
          add(Semantic::TargetTangent, present, [&](size_t i, glm::dvec3 d) { v.tangents[i] += glm::dvec4(d, 0.0); });
      } else {
        unapplied = true;
      }
    }
  }
}

Vertices read_vertices(const Source& src, const tinygltf::Primitive& p, const std::string& where,
                       const Wants& wants, const MorphWeights& weights, bool& unapplied) {
  Vertices v;
  const auto& a = p.attributes;
  v.positions = to_double(read_vec3(src, attribute(a, "POSITION"), Semantic::Position, "POSITION of " + where));
  const size_t n = v.positions.size();
  if (const int i = attribute(a, "NORMAL"); i >= 0) {
    v.normals = to_double(read_vec3(src, i, Semantic::Normal, "NORMAL of " + where));
    check_count(src, i, "NORMAL of " + where, v.normals.size(), n);
    // §3.7.2.1: without normals, the file's tangents are ignored.
    if (const int t = attribute(a, "TANGENT"); t >= 0 && wants.tangents) {
      v.tangents = to_double(read_vec4(src, t, Semantic::Tangent, "TANGENT of " + where));
      check_count(src, t, "TANGENT of " + where, v.tangents.size(), n);
    }
  }
  for (int set = 0; set < 2; ++set) {
    const std::string name = "TEXCOORD_" + std::to_string(set);
    if (const int i = attribute(a, name.c_str()); i >= 0 && wants.uv[set]) {
      v.uv[set] = read_texcoords(src, i, name + " of " + where);
      check_count(src, i, name + " of " + where, v.uv[set].size(), n);
    }
  }
  if (const int i = attribute(a, "COLOR_0"); i >= 0 && wants.colors) {
    v.colors = read_vec4(src, i, Semantic::Color, "COLOR_0 of " + where);
    check_count(src, i, "COLOR_0 of " + where, v.colors.size(), n);
    for (glm::vec4& c : v.colors) c = glm::clamp(c, 0.0f, 1.0f);  // §3.7.2.1: COLOR_0 clamped to [0, 1]
  }
  apply_targets(src, p, where, weights, v, unapplied);
  return v;
}

// §3.7.3.3 "Joint Hierarchy" / "Skinned Mesh Attributes": each vertex moved
// by the skin matrix S = sum_k w_k J[j_k] over JOINTS_0/WEIGHTS_0 and,
// when present, JOINTS_1/WEIGHTS_1 (the joint matrices J of `skin`),
// after the morph targets: positions by S, normals by S's inverse
// transpose, tangents by its linear part with the handedness flipped where
// det S < 0. Weights are used divided by their sum (exporters write sums a
// few ulp from 1, and some far from it); a vertex whose weights sum to
// zero, or not to a finite number, keeps its position (S = identity). The
// primitive's winding is kept (a skin has no one determinant). In double.
void apply_skin(const Source& src, const tinygltf::Primitive& p, const std::string& where, const SkinPose& skin,
                Vertices& v) {
  const size_t n = v.positions.size();
  std::vector<glm::dmat4> s(n, glm::dmat4(0.0));
  std::vector<double> sum(n, 0.0);
  for (int set = 0; set < 2; ++set) {
    const std::string jn = "JOINTS_" + std::to_string(set), wn = "WEIGHTS_" + std::to_string(set);
    const int ja = attribute(p.attributes, jn.c_str()), wa = attribute(p.attributes, wn.c_str());
    if (ja < 0 && wa < 0 && set == 1) break;
    if (ja < 0 || wa < 0)
      src.fail(where + " is drawn by a skinned node (skin " + std::to_string(skin.skin) + ") but has " +
               (ja < 0 ? "no " + jn : "no " + wn) + " (a skinned primitive needs " + jn + " and " + wn + ")");
    const std::vector<glm::vec4> joints = read_vec4(src, ja, Semantic::Joints, jn + " of " + where);
    const std::vector<glm::vec4> weights = read_vec4(src, wa, Semantic::Weights, wn + " of " + where);
    check_count(src, ja, jn + " of " + where, joints.size(), n);
    check_count(src, wa, wn + " of " + where, weights.size(), n);
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k < 4; ++k) {
        const double w = weights[i][k];
        if (w == 0.0) continue;  // a joint of weight 0 does not count, whatever its index
        const size_t j = size_t(joints[i][k]);
        if (j >= skin.joints.size())
          src.fail("accessor " + std::to_string(ja) + " (" + jn + " of " + where + ") element " + std::to_string(i) +
                   " names joint " + std::to_string(j) + ", but skin " + std::to_string(skin.skin) + " has " +
                   std::to_string(skin.joints.size()) + " joints");
        s[i] += w * skin.joints[j];
        sum[i] += w;
      }
  }
  for (size_t i = 0; i < n; ++i) {
    if (!(sum[i] != 0.0) || !std::isfinite(sum[i])) continue;
    const glm::dmat4 m = s[i] / sum[i];
    const glm::dmat3 linear(m);
    v.positions[i] = glm::dvec3(m * glm::dvec4(v.positions[i], 1.0));
    if (!v.normals.empty()) v.normals[i] = glm::transpose(glm::inverse(linear)) * v.normals[i];
    if (!v.tangents.empty()) {
      const double w = glm::determinant(linear) < 0.0 ? -v.tangents[i].w : v.tangents[i].w;
      v.tangents[i] = glm::dvec4(linear * glm::dvec3(v.tangents[i]), w);
    }
  }
}

// A Deformation's vertices for this primitive (scene/deformation.hpp): the
// file's positions, POSITION deltas of every morph target (zeros for a
// target without POSITION), and the binding's matrices: a skinned
// instance's JOINTS_n offset by its skin's first slot, a rigid one's one
// slot at weight 1. Returns the first vertex's index.
uint32_t capture_vertices(const Source& src, const tinygltf::Primitive& p, const std::string& where, Builder& out) {
  Deformation& d = *out.deform;
  const DeformBinding& b = out.binding;
  const std::vector<glm::vec3> rest =
      read_vec3(src, attribute(p.attributes, "POSITION"), Semantic::Position, "POSITION of " + where);
  const size_t n = rest.size();
  if (d.vertices.size() + n > UINT32_MAX) src.fail("the scene has more than 2^32 vertices to deform");
  const uint32_t base = uint32_t(d.vertices.size());
  if (p.targets.size() != b.weight_count)
    src.fail(where + " has " + std::to_string(p.targets.size()) + " morph targets, its mesh's first primitive " +
             std::to_string(b.weight_count) + " (§3.7.2.2: every primitive has as many)");
  std::vector<std::vector<glm::vec3>> deltas(b.weight_count);
  for (size_t t = 0; t < deltas.size(); ++t) {
    const int a = attribute(p.targets[t], "POSITION");
    deltas[t] = a < 0 ? std::vector<glm::vec3>(n, glm::vec3(0.0f))
                      : read_vec3(src, a, Semantic::TargetPosition,
                                  "POSITION of morph target " + std::to_string(t) + " of " + where);
    check_count(src, a, "POSITION of morph target " + std::to_string(t) + " of " + where, deltas[t].size(), n);
  }
  std::vector<glm::vec3> normals;
  std::vector<std::vector<glm::vec3>> normal_targets(d.normals ? b.weight_count : 0);
  if (const int a = attribute(p.attributes, "NORMAL"); d.normals && a >= 0) {
    normals = read_vec3(src, a, Semantic::Normal, "NORMAL of " + where);
    for (size_t t = 0; t < normal_targets.size(); ++t) {
      const int na = attribute(p.targets[t], "NORMAL");
      const std::string role = "NORMAL of morph target " + std::to_string(t) + " of " + where;
      normal_targets[t] = na < 0 ? std::vector<glm::vec3>(n, glm::vec3(0.0f)) : read_vec3(src, na, Semantic::TargetNormal, role);
      check_count(src, na, role, normal_targets[t].size(), n);
    }
  }
  std::vector<glm::vec4> joints[2], weights[2];
  for (int set = 0; set < 2 && b.skinned; ++set) {
    const std::string jn = "JOINTS_" + std::to_string(set), wn = "WEIGHTS_" + std::to_string(set);
    const int ja = attribute(p.attributes, jn.c_str()), wa = attribute(p.attributes, wn.c_str());
    if (ja < 0 || wa < 0) continue;  // set 0 is there: apply_skin checked it
    joints[set] = read_vec4(src, ja, Semantic::Joints, jn + " of " + where);
    weights[set] = read_vec4(src, wa, Semantic::Weights, wn + " of " + where);
  }
  for (size_t i = 0; i < n; ++i) {
    gpu::GpuDeformVertex v{};
    v.rest = glm::vec4(rest[i], 0.0f);
    if (!normals.empty()) v.normal = glm::vec4(normals[i], 1.0f);
    if (b.skinned) {
      for (int k = 0; k < 4; ++k) {  // a joint of weight 0 may name any index: it names slot 0 of the skin
        v.weights0[k] = weights[0][i][k];
        v.joints0[k] = b.matrix_base + (v.weights0[k] != 0.0f ? uint32_t(joints[0][i][k]) : 0u);
        if (joints[1].empty()) continue;
        v.weights1[k] = weights[1][i][k];
        v.joints1[k] = b.matrix_base + (v.weights1[k] != 0.0f ? uint32_t(joints[1][i][k]) : 0u);
      }
    } else {
      v.joints0 = glm::uvec4(b.matrix_base);
      v.weights0 = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
      v.joints1 = glm::uvec4(b.matrix_base);
    }
    v.morph = glm::uvec4(uint32_t(d.deltas.size()), b.weight_count, b.weight_base, 0u);
    for (size_t t = 0; t < deltas.size(); ++t) {
      d.deltas.push_back(glm::vec4(deltas[t][i], 0.0f));
      if (d.normals) d.normal_deltas.push_back(normals.empty() ? glm::vec4(0.0f) : glm::vec4(normal_targets[t][i], 0.0f));
    }
    d.vertices.push_back(v);
  }
  return base;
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
                      const Builder& out) {
  if (p.material < 0) {  // glTF 2.0 §3.9 "Default Material": white (added by the loader)
    CHECK(out.default_material >= 0);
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

bool usable(const glm::dvec3& v) {
  const double len = glm::length(v);
  return len > 0.0 && std::isfinite(len);
}

glm::dvec3 unit_or(const glm::dvec3& v, const glm::dvec3& fallback) {
  return usable(v) ? glm::normalize(v) : fallback;
}

// Appends the triangles `tri` (vertex ids), dropping non-finite ones;
// with a Deformation, each kept corner's vertex (deform_base + its id) too.
void emit(const Vertices& v, const std::vector<uint32_t>& tri, const Transform& xf, uint32_t material,
          const Wants& wants, uint32_t deform_base, Builder& out) {
  Scene& s = out.scene;
  const Needs& needs = out.needs;
  const glm::mat3x2 normal_map_uv = s.materials[material].normal_texture.transform;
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
    if (out.deform)
      for (uint32_t k : id) out.deform->corners.push_back(deform_base + k);
    const glm::dvec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
    const glm::dvec3 face_unit = unit_or(face, glm::dvec3(0.0, 0.0, 1.0));
    // Unit world normals; zero for triangles without (shading then uses the
    // geometric normal); the face normal where a transformed one degenerates.
    glm::dvec3 n[3] = {face_unit, face_unit, face_unit};
    for (int k = 0; k < 3 && !v.normals.empty(); ++k)
      n[k] = unit_or(xf.normal * glm::dvec3(v.normals[id[k]]), face_unit);
    if (needs.normals)
      for (int k = 0; k < 3; ++k) s.normals.push_back(v.normals.empty() ? glm::vec3(0.0f) : glm::vec3(n[k]));
    if (needs.tangents) {
      if (!v.tangents.empty()) {  // the file's, to world space
        for (int k = 0; k < 3; ++k) {
          const glm::dvec4& ft = v.tangents[id[k]];
          const glm::dvec3 wt = unit_or(xf.linear * glm::dvec3(ft), any_tangent(n[k]));
          s.tangents.push_back(glm::vec4(glm::vec3(wt), (ft.w < 0.0) != xf.flip ? -1.0f : 1.0f));
        }
      } else if (wants.normal_map_set >= 0) {
        const std::vector<glm::vec2>& uv = v.uv[wants.normal_map_set];
        glm::dvec2 c[3] = {};
        for (int k = 0; k < 3 && !uv.empty(); ++k)  // in the normal map's (transformed) coordinates
          c[k] = glm::dvec2(normal_map_uv * glm::vec3(uv[id[k]], 1.0f));
        const TriangleTangent tt = triangle_tangent(p, c, face);
        for (int k = 0; k < 3; ++k) s.tangents.push_back(corner_tangent(tt, n[k]));
      } else {
        s.tangents.insert(s.tangents.end(), 3, glm::vec4(0.0f));
      }
    }
    for (int set = 0; set < 2; ++set) {
      if (!(set == 0 ? needs.texcoords0 : needs.texcoords1)) continue;
      std::vector<glm::vec2>& dst = set == 0 ? s.texcoords : s.texcoords1;
      for (int k = 0; k < 3; ++k) dst.push_back(v.uv[set].empty() ? glm::vec2(0.0f) : v.uv[set][id[k]]);
    }
    if (needs.colors)
      for (int k = 0; k < 3; ++k) s.colors.push_back(v.colors.empty() ? glm::vec4(1.0f) : v.colors[id[k]]);
  }
}

// The texture coordinate sets the material reads, as bits (set 0: 1, set 1: 2).
unsigned sets_read(const Material& m) {
  unsigned sets = 0;
  for (const TextureRef* r : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                              &m.occlusion_texture, &m.emissive_texture})
    if (r->used()) sets |= 1u << r->texcoord;
  return sets;
}

Wants wants_for(const tinygltf::Primitive& p, const Material& m, const Needs& needs) {
  Wants w;
  w.uv[0] = needs.texcoords0;
  w.uv[1] = needs.texcoords1;
  w.colors = needs.colors;
  // The file's tangents wherever the scene carries tangents; generated ones
  // only where this material has a normal map and the file gives none.
  w.tangents = needs.tangents;
  const bool file_tangents = attribute(p.attributes, "TANGENT") >= 0 && attribute(p.attributes, "NORMAL") >= 0;
  if (m.normal_texture.used() && !file_tangents) {
    w.normal_map_set = int(m.normal_texture.texcoord);
    w.uv[w.normal_map_set] = true;
  }
  return w;
}

// A texture coordinate set a material reads that the mesh lacks: zeros,
// with one warning per mesh and set.
void warn_missing_sets(const Source& src, const tinygltf::Primitive& p, int mesh, uint32_t material,
                       Builder& out) {
  const unsigned sets = sets_read(out.scene.materials[material]);
  for (uint32_t set = 0; set < 2; ++set) {
    const std::string name = "TEXCOORD_" + std::to_string(set);
    if (!(sets & (1u << set)) || attribute(p.attributes, name.c_str()) >= 0) continue;
    if (!out.warned_texcoords.insert({mesh, set}).second) continue;
    const std::string who = p.material < 0 ? "its material" : material_label(src.model, p.material);
    out.scene.warnings.push_back("mesh " + std::to_string(mesh) + name_suffix(src.model.meshes[size_t(mesh)].name) +
                                 " has no " + name + ", which " + who +
                                 " reads: its texture coordinates are zero there");
  }
}

void append_primitive(const Source& src, int mesh, int index, const Transform& xf,
                      const MorphWeights& weights, const SkinPose* skin, Builder& out) {
  const auto& p = src.model.meshes[size_t(mesh)].primitives[size_t(index)];
  const std::string where = primitive_label(src.model, mesh, index);
  if (p.mode >= TINYGLTF_MODE_POINTS && p.mode <= TINYGLTF_MODE_LINE_STRIP) {
    ++out.scene.skipped_points_lines;
    return;
  }
  if (p.mode < TINYGLTF_MODE_POINTS || p.mode > TINYGLTF_MODE_TRIANGLE_FAN)
    src.fail(where + " has mode " + std::to_string(p.mode) + ", not a glTF primitive mode (0 to 6)");
  // §3.7.2.1: a primitive without POSITION is not rendered.
  if (attribute(p.attributes, "POSITION") < 0) return;
  const uint32_t material = material_for(src, p, where, out);
  const Wants wants = wants_for(p, out.scene.materials[material], out.needs);
  warn_missing_sets(src, p, mesh, material, out);
  bool unapplied = false;
  Vertices v = read_vertices(src, p, where, wants, weights, unapplied);
  if (skin) apply_skin(src, p, where, *skin, v);
  if (unapplied) out.unapplied_target_meshes.insert(mesh);
  const uint32_t deform_base = out.deform ? capture_vertices(src, p, where, out) : 0u;
  emit(v, assemble(p.mode, vertex_ids(src, p, where, v.positions.size())), xf, material, wants, deform_base, out);
}

}  // namespace

bool drawn(const tinygltf::Primitive& p) {
  return p.mode >= TINYGLTF_MODE_TRIANGLES && p.mode <= TINYGLTF_MODE_TRIANGLE_FAN &&
         attribute(p.attributes, "POSITION") >= 0;
}

uint64_t mesh_triangles(const Source& src, int mesh) {
  uint64_t triangles = 0;
  for (const auto& p : src.model.meshes[size_t(mesh)].primitives) {
    if (!drawn(p)) continue;
    const uint64_t n = readable_count(src, p.indices >= 0 ? p.indices : attribute(p.attributes, "POSITION"));
    triangles += p.mode == TINYGLTF_MODE_TRIANGLES ? n / 3 : n >= 3 ? n - 2 : 0;
  }
  return triangles;
}

void append_mesh(const Source& src, int mesh, const glm::dmat4& world, const MorphWeights& weights,
                 const SkinPose* skin, Builder& out) {
  const Transform xf = make_transform(skin ? glm::dmat4(1.0) : world);
  const auto& primitives = src.model.meshes[size_t(mesh)].primitives;
  for (size_t i = 0; i < primitives.size(); ++i) append_primitive(src, mesh, int(i), xf, weights, skin, out);
}

}  // namespace vkrt::gltf
