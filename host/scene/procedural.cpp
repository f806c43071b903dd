#include "scene/procedural.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "check.hpp"

namespace vkrt {
namespace {

constexpr uint64_t MAX_TRIANGLES = 1ull << 28;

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

}  // namespace

bool is_procedural_spec(const std::string& spec) { return spec.rfind("procedural:", 0) == 0; }

Scene make_procedural_scene(const std::string& spec) {
  auto parts = split(spec, ':');
  if (parts.size() < 3 || parts.size() > 4 || parts[1] != "spheres")
    throw Error(spec + ": unknown procedural scene (expected procedural:spheres:N[:SEED])");
  uint64_t wanted = parse_count(spec, parts[2]);
  uint64_t seed = parts.size() == 4 ? parse_count(spec, parts[3]) : 1;
  if (wanted == 0 || wanted > MAX_TRIANGLES)
    throw Error(spec + ": triangle count must be in [1, " + std::to_string(MAX_TRIANGLES) + "]");

  std::vector<glm::vec3> sphere = unit_sphere(20, 32);  // 1248 triangles
  uint64_t per_sphere = sphere.size() / 3;
  uint64_t spheres = (wanted + per_sphere - 1) / per_sphere;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> pos(0.0f, 100.0f), radius(0.2f, 2.0f);
  Scene scene;
  scene.source = spec;
  scene.positions.reserve(spheres * sphere.size());
  for (uint64_t i = 0; i < spheres; ++i) {
    glm::vec3 centre(pos(rng), pos(rng), pos(rng));
    float r = radius(rng);
    for (const glm::vec3& p : sphere) scene.positions.push_back(centre + r * p);
  }
  scene.positions.resize(std::min<uint64_t>(scene.positions.size(), 3 * wanted));  // exactly N triangles
  scene.material_ids.assign(scene.positions.size() / 3, 0);
  scene.materials.push_back(Material{});
  scene.mesh_instances = uint32_t(spheres);
  return scene;
}

}  // namespace vkrt
