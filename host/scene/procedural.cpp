#include "scene/procedural.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "check.hpp"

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

// N random spheres (1248 triangles each) in a cube of side 100.
std::vector<glm::vec3> spheres(uint64_t wanted, uint64_t seed, uint32_t& instances) {
  std::vector<glm::vec3> sphere = unit_sphere(20, 32);  // 1248 triangles
  uint64_t per_sphere = sphere.size() / 3;
  uint64_t count = (wanted + per_sphere - 1) / per_sphere;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> pos(0.0f, 100.0f), radius(0.2f, 2.0f);
  std::vector<glm::vec3> out;
  out.reserve(count * sphere.size());
  for (uint64_t i = 0; i < count; ++i) {
    glm::vec3 centre(pos(rng), pos(rng), pos(rng));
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

}  // namespace

bool is_procedural_spec(const std::string& spec) { return spec.rfind("procedural:", 0) == 0; }

Scene make_procedural_scene(const std::string& spec, float time) {
  auto parts = split(spec, ':');
  if (parts.size() < 3 || parts.size() > 4 || (parts[1] != "spheres" && parts[1] != "terrain"))
    throw Error(spec + ": unknown procedural scene (expected procedural:spheres:N[:SEED] or procedural:terrain:N[:SEED])");
  uint64_t wanted = parse_count(spec, parts[2]);
  uint64_t seed = parts.size() == 4 ? parse_count(spec, parts[3]) : 1;
  if (wanted == 0 || wanted > MAX_TRIANGLES)
    throw Error(spec + ": triangle count must be in [1, " + std::to_string(MAX_TRIANGLES) + "]");

  if (time != 0.0f && parts[1] != "terrain")
    throw Error(spec + ": only procedural:terrain deforms over time (waves that move)");
  Scene scene;
  scene.source = spec;
  scene.mesh_instances = 1;
  scene.positions = parts[1] == "spheres" ? spheres(wanted, seed, scene.mesh_instances) : terrain(wanted, seed, time);
  scene.positions.resize(std::min<uint64_t>(scene.positions.size(), 3 * wanted));  // exactly N triangles
  scene.material_ids.assign(scene.positions.size() / 3, 0);
  scene.materials.push_back(Material{});
  return scene;
}

}  // namespace vkrt
