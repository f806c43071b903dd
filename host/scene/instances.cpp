#include "scene/instances.hpp"

#include <algorithm>
#include <cmath>
#include <cfloat>
#include <limits>

#include "check.hpp"
#include "scene/mesh_append.hpp"

namespace vkrt {

uint64_t InstancedGeometry::triangle_count() const {
  uint64_t n = 0;
  for (const MeshInstance& in : instances) n += meshes[in.mesh].size() / 3;
  return n;
}

void InstancedGeometry::number_primitives() {
  uint64_t next = 0;
  for (MeshInstance& in : instances) {
    CHECK(in.mesh < meshes.size());
    in.first_prim = uint32_t(next);
    next += meshes[in.mesh].size() / 3;
    if (next >= (uint64_t(1) << 32))
      throw Error("instances: " + std::to_string(instances.size()) +
                  " instances would flatten to 2^32 triangles or more (a primitive id is 32 bits)");
  }
}

std::string instances_mode_name(InstancesMode mode) {
  switch (mode) {
    case InstancesMode::Auto: return "auto";
    case InstancesMode::Flatten: return "flatten";
    case InstancesMode::TwoLevel: return "two-level";
  }
  return "?";
}

InstancesMode parse_instances_mode(const std::string& name) {
  for (InstancesMode m : {InstancesMode::Auto, InstancesMode::Flatten, InstancesMode::TwoLevel})
    if (name == instances_mode_name(m)) return m;
  throw Error("--instances: '" + name + "' is none of auto, flatten, two-level");
}

std::vector<uint32_t> InstancedGeometry::mesh_first_prims() const {
  std::vector<uint32_t> first(meshes.size());
  uint64_t next = 0;
  for (size_t m = 0; m < meshes.size(); ++m) {
    first[m] = uint32_t(next);
    next += meshes[m].size() / 3;
  }
  CHECK_MSG(next < (uint64_t(1) << 32), "instances: the meshes have 2^32 triangles or more");
  return first;
}

InstancedGeometry one_instance(const Scene& scene) {
  InstancedGeometry g;
  g.meshes.push_back(scene.positions);
  g.attributes = {scene.material_ids, scene.normals, scene.tangents,
                  scene.texcoords, scene.texcoords1, scene.colors};
  g.instances.push_back({0, glm::dmat4(1.0), 0});
  g.number_primitives();
  return g;
}

bool mirrors(const glm::dmat4& m) { return glm::determinant(glm::dmat3(m)) < 0.0; }

glm::vec3 to_world(const glm::dmat4& m, const glm::vec3& p) {
  return glm::vec3(glm::dvec3(m * glm::dvec4(glm::dvec3(p), 1.0)));
}

std::vector<glm::vec3> flatten_instances(const InstancedGeometry& g) {
  std::vector<glm::vec3> out;
  out.reserve(size_t(3 * g.triangle_count()));
  for (const MeshInstance& in : g.instances) {
    const std::vector<glm::vec3>& mesh = g.meshes[in.mesh];
    const bool flip = mirrors(in.object_to_world);
    for (size_t t = 0; t + 2 < mesh.size(); t += 3) {
      out.push_back(to_world(in.object_to_world, mesh[t]));
      out.push_back(to_world(in.object_to_world, mesh[t + (flip ? 2 : 1)]));
      out.push_back(to_world(in.object_to_world, mesh[t + (flip ? 1 : 2)]));
    }
  }
  return out;
}

Bounds instance_world_box(const Bounds& mesh_box, const glm::dmat4& m) {
  if (mesh_box.empty()) return {};
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p((corner & 1) ? mesh_box.hi.x : mesh_box.lo.x, (corner & 2) ? mesh_box.hi.y : mesh_box.lo.y,
                       (corner & 4) ? mesh_box.hi.z : mesh_box.lo.z);
    const glm::dvec3 w(m * glm::dvec4(p, 1.0));
    lo = glm::min(lo, w);
    hi = glm::max(hi, w);
  }
  Bounds box;
  for (int k = 0; k < 3; ++k) {
    // Every flattened vertex is float(x) of an x in [lo, hi] (up to double
    // rounding), so the float box rounded outward holds it; 2 ulps more
    // cover the double rounding. (What the ray's transform rounds is not
    // covered here: it decides only rays at an edge, which the comparison
    // with the flattened reference allows for: brute_force.hpp's world_error.)
    const float magnitude = float(std::max(std::fabs(lo[k]), std::fabs(hi[k])));
    const float ulp = std::nextafter(magnitude, std::numeric_limits<float>::infinity()) - magnitude;
    float l = float(lo[k]), h = float(hi[k]);
    if (double(l) > lo[k]) l = std::nextafter(l, -std::numeric_limits<float>::infinity());
    if (double(h) < hi[k]) h = std::nextafter(h, std::numeric_limits<float>::infinity());
    box.lo[k] = l - 2.0f * ulp;
    box.hi[k] = h + 2.0f * ulp;
  }
  return box;
}

Bounds instanced_bounds(const InstancedGeometry& g) {
  std::vector<Bounds> mesh_boxes(g.meshes.size());
  for (size_t m = 0; m < g.meshes.size(); ++m)
    for (const glm::vec3& p : g.meshes[m]) mesh_boxes[m].grow(p);
  Bounds b;
  for (const MeshInstance& in : g.instances) {
    const Bounds box = instance_world_box(mesh_boxes[in.mesh], in.object_to_world);
    if (!box.empty()) b.grow(box);
  }
  return b;
}

namespace {

// The eigenvalues of a symmetric 3x3 matrix (Smith 1961, the trigonometric
// solution of its characteristic cubic), ascending.
glm::dvec3 symmetric_eigenvalues(const glm::dmat3& a) {
  const double p1 = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  const double q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
  if (p1 == 0.0) {
    double e[3] = {a[0][0], a[1][1], a[2][2]};
    std::sort(e, e + 3);
    return {e[0], e[1], e[2]};
  }
  const double p2 = (a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) + (a[2][2] - q) * (a[2][2] - q) +
                    2.0 * p1;
  const double p = std::sqrt(p2 / 6.0);
  const glm::dmat3 b = (1.0 / p) * (a - q * glm::dmat3(1.0));
  const double r = std::clamp(glm::determinant(b) / 2.0, -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  const double hi = q + 2.0 * p * std::cos(phi), lo = q + 2.0 * p * std::cos(phi + 2.0943951023931957);
  return {lo, 3.0 * q - hi - lo, hi};
}

// cond(L), largest over smallest singular value, from the eigenvalues of
// L^T L (their square roots): accurate to about 1e-16 of the largest
// eigenvalue, so for conditions up to kMaxInstanceCondition (1e8 between
// the eigenvalues) to about 1e-8 relative.
double condition(const glm::dmat3& l) {
  const glm::dvec3 e = symmetric_eigenvalues(glm::transpose(l) * l);
  return e.x > 0 ? std::sqrt(e.z / e.x) : INFINITY;
}

}  // namespace

double max_condition(const InstancedGeometry& g) {
  double worst = 0;
  for (const MeshInstance& in : g.instances) worst = std::max(worst, condition(glm::dmat3(in.object_to_world)));
  return worst;
}

std::string instance_problem(const Bounds& mesh_box, const glm::dmat4& m, Bounds* world_box) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return "its transform is not finite";
  const glm::dmat3 l(m);
  const double det = glm::determinant(l);
  if (!(std::fabs(det) > 0.0) || !std::isfinite(det)) return "its transform is singular (determinant 0)";
  if (const double c = condition(l); !(c <= kMaxInstanceCondition))
    return "its transform stretches one direction " + std::to_string(c) +
           " times more than another (condition number; two levels take at most 10^4: beyond, the ray's transform "
           "loses too much of float's precision)";
  const glm::dmat3 inv = glm::inverse(l);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(float(inv[c][r])) || (inv[c][r] != 0.0 && std::fabs(float(inv[c][r])) < FLT_MIN))
        return "its inverse is not a normal float matrix (a scale beyond float's range)";
  if (mesh_box.empty()) {
    if (world_box) *world_box = Bounds{};
    return "";
  }
  const Bounds box = instance_world_box(mesh_box, m);
  if (!coordinate_in_range(glm::dvec3(box.lo)) || !coordinate_in_range(glm::dvec3(box.hi)))
    return "its world box reaches coordinates of 1.8e18 or more";
  if (world_box) *world_box = box;
  return "";
}

}  // namespace vkrt
