#include "scene/procedural.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "check.hpp"
#include "scene/instances.hpp"

namespace vkrt {
namespace {

constexpr uint64_t MAX_TRIANGLES = kMaxSceneTriangles;  // scene.hpp

// A closed UV sphere of radius 1: 2 * rings * segments - 2 * segments triangles.
std::vector<glm::vec3> unit_sphere(int rings, int segments) {
  auto point = [&](int r, int s) {
    float theta = float(M_PI) * r / rings, phi = 2.0f * float(M_PI) * (s % segments) / segments;
    if (r == 0 || r == rings) phi = 0;
    return glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
  };
  std::vector<glm::vec3> out;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      glm::vec3 a = point(r, s), b = point(r + 1, s), c = point(r + 1, s + 1), d = point(r, s + 1);
      if (r != rings - 1) out.insert(out.end(), {a, b, c});
      if (r != 0) out.insert(out.end(), {a, c, d});
    }
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  for (std::string p; std::getline(in, p, sep);) parts.push_back(p);
  return parts;
}

uint64_t parse_count(const std::string& spec, const std::string& text) {
  char* end = nullptr;
  unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || text[0] == '-') throw Error(spec + ": '" + text + "' is not a count");
  return v;
}

// N random spheres (1216 triangles each) in a cube of side 100.
std::vector<glm::vec3> spheres(uint64_t wanted, uint64_t seed, uint32_t& instances) {
  std::vector<glm::vec3> sphere = unit_sphere(20, 32);  // 1216 triangles
  uint64_t per_sphere = sphere.size() / 3;
  uint64_t count = (wanted + per_sphere - 1) / per_sphere;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> pos(0.0f, 100.0f), radius(0.2f, 2.0f);
  std::vector<glm::vec3> out;
  out.reserve(count * sphere.size());
  for (uint64_t i = 0; i < count; ++i) {
    // Drawn z, y, x (one order for every compiler: the one GCC gave these
    // scenes before; the order of a call's arguments is unspecified).
    const float z = pos(rng), y = pos(rng), x = pos(rng);
    const glm::vec3 centre(x, y, z);
    float r = radius(rng);
    for (const glm::vec3& p : sphere) out.push_back(centre + r * p);
  }
  instances = uint32_t(count);
  return out;
}

// A displaced terrain facing +z (the frontal camera): a g x g grid of quads
// over [0, 100]^2 in x-y, z = a sum of 8 random sine waves (wavelengths 6 to
// 60, amplitudes proportional to the wavelength, about +-10 in all), two
// triangles per quad, row by row.
// `time` in [0, 1] moves the waves: wave i's phase advances by 2 pi c_i t,
// c_i from 0.25 to 0.75 cycles over the sequence (a separate generator, so time 0
// is the still terrain).
std::vector<glm::vec3> terrain(uint64_t wanted, uint64_t seed, float time) {
  const uint64_t g = std::max<uint64_t>(1, uint64_t(std::ceil(std::sqrt(double(wanted) / 2.0))));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  struct Wave {
    glm::vec2 k;
    float amplitude, phase;
  };
  std::vector<Wave> waves;
  std::mt19937_64 motion(seed ^ 0x9e3779b97f4a7c15ull);
  for (int i = 0; i < 8; ++i) {
    const float wavelength = 6.0f * std::pow(10.0f, unit(rng)), angle = 2.0f * float(M_PI) * unit(rng);
    waves.push_back({glm::vec2(std::cos(angle), std::sin(angle)) * (2.0f * float(M_PI) / wavelength),
                     0.06f * wavelength, 2.0f * float(M_PI) * unit(rng)});
    const float cycles = 0.25f + 0.5f * unit(motion);
    if (time != 0.0f) waves.back().phase += 2.0f * float(M_PI) * cycles * time;
  }
  auto point = [&](uint64_t i, uint64_t j) {
    const glm::vec2 xy(100.0f * float(i) / float(g), 100.0f * float(j) / float(g));
    float z = 0;
    for (const Wave& w : waves) z += w.amplitude * std::sin(glm::dot(w.k, xy) + w.phase);
    return glm::vec3(xy, z);
  };
  std::vector<glm::vec3> row0(g + 1), row1(g + 1), out;
  out.reserve(6 * g * g);
  for (uint64_t i = 0; i <= g; ++i) row0[i] = point(i, 0);
  for (uint64_t j = 0; j < g && out.size() < 3 * wanted; ++j) {
    for (uint64_t i = 0; i <= g; ++i) row1[i] = point(i, j + 1);
    for (uint64_t i = 0; i < g; ++i) out.insert(out.end(), {row0[i], row0[i + 1], row1[i + 1], row0[i], row1[i + 1], row1[i]});
    std::swap(row0, row1);
  }
  return out;
}

// A closed torus (major radius 1, minor r) around the y axis: 2 * rings * segments triangles.
std::vector<glm::vec3> torus(int rings, int segments, float r) {
  auto point = [&](int i, int j) {
    const float u = 2.0f * float(M_PI) * float(i % rings) / rings, v = 2.0f * float(M_PI) * float(j % segments) / segments;
    return glm::vec3((1.0f + r * std::cos(v)) * std::cos(u), r * std::sin(v), (1.0f + r * std::cos(v)) * std::sin(u));
  };
  std::vector<glm::vec3> out;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const glm::vec3 a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1), d = point(i, j + 1);
      out.insert(out.end(), {a, b, c, a, c, d});
    }
  return out;
}

// The teapot in a stadium (the lecture's case against the regular grid): a
// small dense object of about N triangles (a squashed sphere for the body
// and a torus for the handle, 2 units across) at the centre of a stadium
// 2000 units across made of 1,026 large triangles (a field and 8 tiers of
// 64 sloped quads). `seed` turns the object about y.
std::vector<glm::vec3> stadium(uint64_t wanted, uint64_t seed) {
  std::vector<glm::vec3> out;
  // The stadium: the field at y = 0 and tiers rising outwards.
  const float field = 600.0f;
  out.insert(out.end(), {{-field, 0, -field}, {field, 0, -field}, {field, 0, field},
                         {-field, 0, -field}, {field, 0, field}, {-field, 0, field}});
  const int segments = 64, tiers = 8;
  for (int t = 0; t < tiers; ++t)
    for (int k = 0; k < segments; ++k) {
      auto ring = [&](int tier, int seg) {
        const float a = 2.0f * float(M_PI) * float(seg % segments) / segments;
        const float radius = 700.0f + 40.0f * float(tier), height = 30.0f * float(tier);
        return glm::vec3(radius * std::cos(a), height, radius * std::sin(a));
      };
      const glm::vec3 a = ring(t, k), b = ring(t, k + 1), c = ring(t + 1, k + 1), d = ring(t + 1, k);
      out.insert(out.end(), {a, b, c, a, c, d});
    }
  // The object: 7/8 of the triangles for the body, 1/8 for the handle.
  const uint64_t body_tris = std::max<uint64_t>(wanted * 7 / 8, 64), handle_tris = std::max<uint64_t>(wanted / 8, 32);
  const int body_segments = std::max(8, int(std::sqrt(double(body_tris) / 2.0)));
  const int body_rings = std::max(4, int(body_tris / (2 * uint64_t(body_segments))) + 1);
  const int handle_segments = std::max(8, int(std::sqrt(double(handle_tris) / 4.0)));
  const int handle_rings = std::max(8, int(handle_tris / (2 * uint64_t(handle_segments))) + 1);
  const float turn = 0.7f * float(seed);
  const glm::mat3 rot(std::cos(turn), 0, -std::sin(turn), 0, 1, 0, std::sin(turn), 0, std::cos(turn));
  for (const glm::vec3& p : unit_sphere(body_rings, body_segments)) out.push_back(rot * (p * glm::vec3(1.0f, 0.7f, 1.0f)) + glm::vec3(0, 1, 0));
  for (const glm::vec3& p : torus(handle_rings, handle_segments, 0.12f)) {
    const glm::vec3 q(p.x * 0.4f + 1.0f, p.z * 0.4f, p.y);  // a ring in the x-y plane beside the body
    out.push_back(rot * q + glm::vec3(0, 1, 0));
  }
  return out;
}

// One tree of the forest, 2 units tall, its foot at the origin, +y up: a
// trunk (a stretched sphere) and a canopy of 80 spheres of 1216 triangles,
// 98,240 triangles in all.
std::vector<glm::vec3> tree() {
  std::vector<glm::vec3> out;
  for (const glm::vec3& p : unit_sphere(16, 32)) out.push_back(p * glm::vec3(0.08f, 0.6f, 0.08f) + glm::vec3(0, 0.6f, 0));
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), radius(0.08f, 0.2f);
  const std::vector<glm::vec3> sphere = unit_sphere(20, 32);
  for (int i = 0; i < 80; ++i) {
    const float dz = u(rng), dy = u(rng), dx = u(rng);  // z, y, x, as spheres() draws them
    const glm::vec3 d(dx, dy, dz);
    const glm::vec3 centre = glm::vec3(0, 1.4f, 0) + glm::vec3(0.45f, 0.5f, 0.45f) * d;
    const float r = radius(rng);
    for (const glm::vec3& p : sphere) out.push_back(centre + r * p);
  }
  return out;
}

}  // namespace

uint64_t forest_tree_triangles() { return tree().size() / 3; }

bool is_procedural_spec(const std::string& spec) { return spec.rfind("procedural:", 0) == 0; }

Scene make_procedural_forest(const std::string& spec, bool must_flatten) {
  auto parts = split(spec, ':');
  if (parts.size() < 3 || parts.size() > 4 || parts[1] != "forest")
    throw Error(spec + ": expected procedural:forest:N[:SEED]");
  const uint64_t trees = parse_count(spec, parts[2]);
  const uint64_t seed = parts.size() == 4 ? parse_count(spec, parts[3]) : 1;
  if (trees == 0 || trees > kMaxForestTrees)
    throw Error(spec + ": the tree count must be in [1, " + std::to_string(kMaxForestTrees) + "]");
  auto geometry = std::make_shared<InstancedGeometry>();
  geometry->meshes.push_back(tree());
  geometry->attributes.material_ids.assign(geometry->meshes[0].size() / 3, 0);  // the default material
  // Trees on a jittered square grid 2 units apart, turned about +y, 0.7 to
  // 1.3 times their size, one in eight mirrored.
  const uint64_t side = uint64_t(std::ceil(std::sqrt(double(trees))));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5), angle(0.0, 6.283185307179586), size(0.7, 1.3);
  for (uint64_t i = 0; i < trees; ++i) {
    const double jz = jitter(rng), jx = jitter(rng);  // z, then x
    const glm::dvec3 at(2.0 * double(i % side) + jx, 0.0, 2.0 * double(i / side) + jz);
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), at);
    m = glm::rotate(m, angle(rng), glm::dvec3(0, 1, 0));
    const double k = size(rng);
    m = glm::scale(m, glm::dvec3(rng() % 8 == 0 ? -k : k, k, k));
    geometry->instances.push_back({0, m, 0});
  }
  geometry->number_primitives();
  Scene scene;
  scene.source = spec;
  scene.mesh_instances = uint32_t(trees);
  scene.materials.push_back(Material{});
  const uint64_t total = geometry->triangle_count();
  if (must_flatten || total <= kForestFlattenedUpTo) {
    if (total > MAX_TRIANGLES)
      throw Error(spec + ": " + std::to_string(total) + " triangles do not flatten (at most 2^28): trace it in "
                  "two levels (--instances two-level or auto)");
    scene.positions = flatten_instances(*geometry);
    scene.material_ids.assign(scene.positions.size() / 3, 0);
  }
  scene.instances = std::move(geometry);
  return scene;
}

Scene make_procedural_scene(const std::string& spec, float time) {
  auto parts = split(spec, ':');
  if (parts.size() >= 2 && parts[1] == "forest") {
    if (time != 0.0f) throw Error(spec + ": only procedural:terrain deforms over time (waves that move)");
    return make_procedural_forest(spec, true);
  }
  if (parts.size() < 3 || parts.size() > 4 || (parts[1] != "spheres" && parts[1] != "terrain" && parts[1] != "stadium"))
    throw Error(spec + ": unknown procedural scene (expected procedural:spheres:N[:SEED], procedural:terrain:N[:SEED], "
                "procedural:stadium:N[:SEED] or procedural:forest:N[:SEED])");
  uint64_t wanted = parse_count(spec, parts[2]);
  uint64_t seed = parts.size() == 4 ? parse_count(spec, parts[3]) : 1;
  if (wanted == 0 || wanted > MAX_TRIANGLES)
    throw Error(spec + ": triangle count must be in [1, " + std::to_string(MAX_TRIANGLES) + "]");

  if (time != 0.0f && parts[1] != "terrain")
    throw Error(spec + ": only procedural:terrain deforms over time (waves that move)");
  Scene scene;
  scene.source = spec;
  scene.mesh_instances = 1;
  if (parts[1] == "stadium") {
    scene.positions = stadium(wanted, seed);  // the stadium and an object of about N triangles
  } else {
    scene.positions = parts[1] == "spheres" ? spheres(wanted, seed, scene.mesh_instances) : terrain(wanted, seed, time);
    scene.positions.resize(std::min<uint64_t>(scene.positions.size(), 3 * wanted));  // exactly N triangles
  }
  scene.material_ids.assign(scene.positions.size() / 3, 0);
  scene.materials.push_back(Material{});
  return scene;
}

}  // namespace vkrt
