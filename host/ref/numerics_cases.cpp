#include "ref/numerics_cases.hpp"

#include <cmath>
#include <random>

#include "scene/scene.hpp"
#include "render/bench_rays.hpp"

namespace vkrt {

using glm::vec3;
using glm::vec4;

std::vector<vec3> split_square(uint32_t points, uint32_t seed, vec3 offset) {
  std::vector<vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.05f, 0.95f);
  for (uint32_t i = 0; i < points; ++i) {
    const size_t t = rng() % (p.size() / 3);
    const vec3 a = p[3 * t], b = p[3 * t + 1], c = p[3 * t + 2];
    float s = u(rng), r = u(rng);
    if (s + r > 1) s = 1 - s, r = 1 - r;
    const vec3 m = a + s * (b - a) + r * (c - a);
    p[3 * t + 2] = m;  // (a, b, m), then (b, c, m) and (c, a, m)
    p.insert(p.end(), {b, c, m, c, a, m});
  }
  for (auto& v : p) v += offset;
  return p;
}

std::vector<vec3> closed_sphere(vec3 centre, float radius, int rings, int segments) {
  auto point = [&](int r, int s) {
    float theta = float(M_PI) * r / rings, phi = 2.0f * float(M_PI) * (s % segments) / segments;
    if (r == 0 || r == rings) phi = 0;  // the poles are one vertex
    return centre + radius * vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
  };
  std::vector<vec3> out;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      vec3 a = point(r, s), b = point(r + 1, s), c = point(r + 1, s + 1), d = point(r, s + 1);
      if (r != rings - 1) out.insert(out.end(), {a, b, c});
      if (r != 0) out.insert(out.end(), {a, c, d});
    }
  return out;
}

std::vector<vec3> cube_grid(vec3 offset) {
  std::vector<vec3> out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      vec3 lo = offset + vec3(i * 1.0f, j * 1.0f, 0.0f), hi = lo + vec3(1.0f);
      vec3 c[8];
      for (int k = 0; k < 8; ++k) c[k] = vec3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
      int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
      for (auto& f : faces) out.insert(out.end(), {c[f[0]], c[f[1]], c[f[2]], c[f[0]], c[f[2]], c[f[3]]});
    }
  return out;
}

namespace {

gpu::Ray ray_down(vec3 at) { return {vec4(at.x, at.y, at.z + 1.0f, 0.0f), vec4(0, 0, -1, INFINITY)}; }

NumericsCase split_square_case(const std::string& name, vec3 offset) {
  NumericsCase c{name, "", split_square(2000, 42 + 2000, offset), {}};
  const uint32_t res = 128;
  for (uint32_t y = 0; y < res; ++y)
    for (uint32_t x = 0; x < res; ++x) c.rays.push_back(ray_down(offset + vec3((x + 0.5f) / res, (y + 0.5f) / res, 0)));
  for (size_t t = 0; t < c.positions.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const vec3 a = c.positions[t + e], b = c.positions[t + (e + 1) % 3];
      c.rays.push_back(ray_down(a));
      c.rays.push_back(ray_down(0.5f * (a + b)));
    }
  for (const gpu::Ray& r : c.rays) {  // strictly inside the square: the mesh closes around the point
    const float x = r.origin_tmin.x - offset.x, y = r.origin_tmin.y - offset.y;
    c.must_hit.push_back(x > 0.0f && x < 1.0f && y > 0.0f && y < 1.0f);
  }
  c.description = std::to_string(c.positions.size() / 3) + " triangles of a split unit square" +
                  (offset == vec3(0) ? std::string() : " at (1e4, 1e4, 0)") +
                  "; rays straight down through pixel centres, every vertex and every edge midpoint";
  return c;
}

NumericsCase far_sphere_case() {
  const vec3 centre(148376.0f, 1234.0f, -223423.0f);
  NumericsCase c{"far-sphere", "a closed sphere (16256 triangles, radius 100) centred at (148376, 1234, -223423); "
                 "65536 random rays from inside",
                 closed_sphere(centre, 100.0f, 64, 128), {}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < 65536; ++i) {
    vec3 o = centre + 50.0f * vec3(u(rng), u(rng), u(rng));
    c.rays.push_back({vec4(o, 0.0f), vec4(u(rng), u(rng), u(rng), INFINITY)});
  }
  c.must_hit.assign(c.rays.size(), 1);  // a closed surface around every origin
  return c;
}

NumericsCase cube_planes_case(const std::string& name, float offset) {
  NumericsCase c{name, "", cube_grid(vec3(offset)), {}};
  Bounds b;
  for (vec3 v : c.positions) b.grow(v);
  c.rays = random_rays(b, 16384, 11);
  // Rays in the planes of the cube faces, along x, y and z.
  for (int i = 0; i <= 4; ++i)
    for (int k = 0; k <= 64; ++k) {
      float z = offset + k / 64.0f, s = offset + float(i);
      c.rays.push_back({vec4(offset - 1.0f, s, z, 0.0f), vec4(1, 0, 0, INFINITY)});
      c.rays.push_back({vec4(s, offset - 1.0f, z, 0.0f), vec4(0, 1, 0, INFINITY)});
      c.rays.push_back({vec4(s, offset + k / 16.0f, offset - 1.0f, 0.0f), vec4(0, 0, 1, INFINITY)});
    }
  // Rays from random points around the grid aimed at cube corners: the
  // float ray passes within rounding of a corner, where box tests without
  // a margin on tfar cull the cube.
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-4.0f, 8.0f);
  for (int i = 0; i < 8192; ++i) {
    const vec3 corner = vec3(offset) + vec3(float(rng() % 5), float(rng() % 5), float(rng() % 2));
    const vec3 from = vec3(offset) + vec3(u(rng), u(rng), u(rng) < 2.0f ? -3.0f : 4.0f);
    c.rays.push_back({vec4(from, 0.0f), vec4(corner - from, INFINITY)});
  }
  c.must_hit.assign(c.rays.size(), 0);
  c.description = "16 unit cubes on node planes" + std::string(offset == 0 ? "" : " at 1e5") +
                  "; random rays, rays along x, y, z in the face planes, rays aimed at cube corners";
  return c;
}

NumericsCase face_plane_case() {
  // A triangle whose box has x in [0, 0.5], rays straight down at x = 0.5
  // and at the vertex (0, 0), direction x exactly +0 or -0: they touch the
  // triangle only on its edges (the reference hits them).
  NumericsCase c{"face-plane", "axis-parallel rays (+-0 direction components) in a box face plane, through a "
                 "triangle's edge and vertex",
                 {{0, 0, 0}, {0.5f, 0, 0}, {0.5f, 1, 0}, {2, 2, 2}, {3, 2, 2}, {2, 3, 2}}, {}};
  for (int i = 1; i < 256; ++i)
    for (float dx : {0.0f, -0.0f}) {
      float y = i / 256.0f;
      c.rays.push_back({vec4(0.5f, y, 1.0f, 0.0f), vec4(dx, 0, -1, INFINITY)});
      c.rays.push_back({vec4(0.0f, 0.0f, 1.0f, 0.0f), vec4(dx, -0.0f, -1, INFINITY)});
    }
  c.must_hit.assign(c.rays.size(), 0);
  return c;
}

}  // namespace

std::vector<NumericsCase> numerics_cases() {
  return {split_square_case("split-square", vec3(0)), split_square_case("split-square-1e4", vec3(1e4f, 1e4f, 0)),
          far_sphere_case(), cube_planes_case("cube-planes", 0.0f), cube_planes_case("cube-planes-1e5", 1e5f),
          face_plane_case()};
}

}  // namespace vkrt
