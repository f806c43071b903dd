// The light-power distribution (host/render/light_distribution.cpp) and the
// light sampling of shaders/shared/light_sampling.h: pick frequencies against
// the powers (exactly from the table, and by chi-square), zero powers never
// picked, degenerate inputs, the build time at a million triangles, uniform
// points on a triangle, and the area-to-solid-angle conversion against a
// brute-force integral over the directions a triangle covers.
#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "check.hpp"
#include "render/light_distribution.hpp"

namespace vkrt {
namespace {

const double PI = 3.14159265358979323846;

// The upper 1e-6 quantile of chi-square (Wilson-Hilferty).
double chi_square_limit(int dof) {
  double a = 2.0 / (9.0 * dof), z = 4.7534;
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

glm::vec2 random_u(std::mt19937& rng) { return {gpu::unit_float(rng()), gpu::unit_float(rng())}; }

std::vector<float> random_powers(size_t n, uint32_t seed, int zeros) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> d(0.01f, 10.0f);
  std::vector<float> p(n);
  for (float& x : p) x = d(rng) * d(rng);  // a wide spread
  for (int k = 0; k < zeros; ++k) p[rng() % n] = 0.0f;
  return p;
}

// The probability with which the table picks each index: slot s gives s
// with probability keep and its alias with 1 - keep, each slot 1 / n.
std::vector<double> table_frequencies(const LightDistribution& d) {
  std::vector<double> f(d.size());
  for (uint32_t s = 0; s < d.size(); ++s) {
    f[s] += double(d.table[s].keep) / d.size();
    f[d.table[s].alias] += (1.0 - double(d.table[s].keep)) / d.size();
  }
  return f;
}

TEST(LightDistribution, TableGivesEachIndexItsShareOfThePower) {
  for (size_t n : {1u, 2u, 3u, 19u, 100u, 2001u}) {
    std::vector<float> p = random_powers(n, uint32_t(n), int(n / 5));
    if (n == 1) p[0] = 3.0f;
    double total = 0;
    for (float x : p) total += x;
    LightDistribution d = make_light_distribution(p);
    ASSERT_EQ(d.size(), n);
    EXPECT_NEAR(d.total_power, total, 1e-9 * total);
    std::vector<double> f = table_frequencies(d);
    for (size_t k = 0; k < n; ++k) {
      ASSERT_NEAR(f[k], p[k] / total, 1e-6 / n + 1e-6 * p[k] / total) << "n " << n << " index " << k;
      ASSERT_FLOAT_EQ(d.probability(uint32_t(k)), float(p[k] / total));
      ASSERT_FLOAT_EQ(d.table[k].alias_pdf, d.probability(d.table[k].alias));
      ASSERT_TRUE(d.table[k].keep >= 0.0f && d.table[k].keep <= 1.0f);
    }
  }
}

TEST(LightDistribution, PickFrequenciesMatchPowers) {
  const size_t n = 64;
  std::vector<float> p = random_powers(n, 7, 6);
  double total = 0, min_share = 1;
  for (float x : p) total += x;
  for (float x : p)
    if (x > 0) min_share = std::min(min_share, x / total);
  LightDistribution d = make_light_distribution(p);
  const size_t samples = size_t(std::ceil(50.0 / min_share));
  std::vector<double> count(n);
  std::mt19937 rng(3);
  for (size_t k = 0; k < samples; ++k) {
    gpu::LightPick pick = d.pick(random_u(rng));
    ASSERT_LT(pick.index, n);
    ASSERT_EQ(pick.probability, d.probability(pick.index));
    count[pick.index] += 1;
  }
  double chi2 = 0;
  int cells = 0;
  for (size_t k = 0; k < n; ++k) {
    if (p[k] == 0) {
      EXPECT_EQ(count[k], 0) << "index " << k << " has power 0";
      continue;
    }
    double e = samples * p[k] / total;
    chi2 += (count[k] - e) * (count[k] - e) / e;
    ++cells;
  }
  EXPECT_LT(chi2, chi_square_limit(cells - 1)) << samples << " picks over " << cells << " lights";
}

// Every slot at both ends of its side, and the slot boundaries: a triangle
// of power 0 never comes out.
TEST(LightDistribution, ZeroPowerIsNeverPicked) {
  std::vector<float> p = {0.0f, 5.0f, 0.0f, 0.0f, 1e-6f, 2.0f, 0.0f, 7.0f, 0.0f};
  LightDistribution d = make_light_distribution(p);
  for (uint32_t s = 0; s < d.size(); ++s) {
    if (p[s] == 0) EXPECT_EQ(d.table[s].keep, 0.0f) << "slot " << s;
    if (d.table[s].keep < 1.0f) EXPECT_GT(p[d.table[s].alias], 0.0f) << "slot " << s;
  }
  for (uint32_t k = 0; k < 1u << 16; ++k) {
    glm::vec2 u(float(k) / 65536.0f, gpu::ONE_MINUS_EPSILON);
    for (float side : {0.0f, 1e-7f, 0.5f, gpu::ONE_MINUS_EPSILON}) {
      u.y = side;
      gpu::LightPick pick = d.pick(u);
      ASSERT_GT(p[pick.index], 0.0f) << u.x << " " << u.y;
      ASSERT_GT(pick.probability, 0.0f);
    }
  }
  std::mt19937 rng(1);
  for (int k = 0; k < 100000; ++k) ASSERT_GT(p[d.pick(random_u(rng)).index], 0.0f);
  EXPECT_EQ(d.pick({1.0f, 1.0f}).index, d.pick({gpu::ONE_MINUS_EPSILON, gpu::ONE_MINUS_EPSILON}).index)
      << "u = 1 is clamped";
}

TEST(LightDistribution, SingleTriangleAndEmptyInputs) {
  std::vector<float> one = {0.25f};
  LightDistribution d = make_light_distribution(one);
  ASSERT_EQ(d.size(), 1u);
  std::mt19937 rng(2);
  for (int k = 0; k < 1000; ++k) {
    gpu::LightPick pick = d.pick(random_u(rng));
    ASSERT_EQ(pick.index, 0u);
    ASSERT_EQ(pick.probability, 1.0f);
  }
  EXPECT_EQ(d.info().count, 1u);
  EXPECT_EQ(d.info().total_power, 0.25f);
  EXPECT_TRUE(make_light_distribution({}).empty());
  std::vector<float> zeros(10, 0.0f);
  LightDistribution z = make_light_distribution(zeros);
  EXPECT_TRUE(z.empty());
  EXPECT_EQ(z.info().count, 0u);
  EXPECT_THROW(z.pick({0.5f, 0.5f}), Error);
}

TEST(LightDistribution, BadPowersAreErrorsNamingTheTriangle) {
  for (float bad : {-1.0f, NAN, INFINITY}) {
    std::vector<float> p = {1.0f, 2.0f, bad, 3.0f};
    try {
      make_light_distribution(p);
      ADD_FAILURE() << "no error for " << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("emissive triangle 2 (of 4)"), std::string::npos) << e.what();
    }
  }
}

// 10^6 triangles, a few without power: the build time is printed (not
// asserted), the table checked.
TEST(LightDistribution, MillionTrianglesBuild) {
  std::vector<float> p = random_powers(1000000, 42, 1000);
  auto t0 = std::chrono::steady_clock::now();
  LightDistribution d = make_light_distribution(p);
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("alias table of %u triangles built in %.1f ms\n", d.size(), ms);
  ASSERT_EQ(d.size(), 1000000u);
  std::vector<double> f = table_frequencies(d);
  double worst = 0;
  for (size_t k = 0; k < p.size(); ++k) {
    double share = p[k] / d.total_power;
    if (p[k] == 0) ASSERT_EQ(f[k], 0.0) << k;
    worst = std::max(worst, std::abs(f[k] - share) / share);
    if (p[k] > 0) ASSERT_NEAR(f[k], share, 1e-5 * share + 1e-12) << k;
  }
  std::printf("largest relative error of a pick frequency: %.2g\n", worst);
}

// The slot takes 32 bits, r = u.x's 24 bits then u.y's top 8: at a slot's
// first r (the smallest with r n >= s 2^32) it is s, one below it is s - 1,
// where the two r differ only in u.y. So each slot gets floor or ceil of
// 2^32 / n values of r (u.x alone would give 16 or 17 each at n = 10^6).
TEST(LightDistribution, SlotsUseThirtyTwoBits) {
  const uint32_t n = 1000000;
  std::mt19937 rng(4);
  std::vector<uint32_t> slots = {1, 2, 12345, n / 2, n - 1};
  for (int k = 0; k < 1000; ++k) slots.push_back(1 + rng() % (n - 1));
  auto u_of = [](uint64_t r) { return glm::vec2(float(r >> 8) / 16777216.0f, float(r & 255) / 256.0f); };
  for (uint32_t s : slots) {
    uint64_t first = (uint64_t(s) << 32) / n + ((uint64_t(s) << 32) % n != 0);
    ASSERT_EQ(gpu::light_slot(n, u_of(first)).slot, s);
    ASSERT_EQ(gpu::light_slot(n, u_of(first - 1)).slot, s - 1);
    ASSERT_EQ(gpu::light_slot(n, u_of(first)).side, 0.0f);
  }
  EXPECT_EQ(gpu::light_slot(n, {0.0f, 0.0f}).slot, 0u);
  EXPECT_EQ(gpu::light_slot(n, {gpu::ONE_MINUS_EPSILON, gpu::ONE_MINUS_EPSILON}).slot, n - 1);
  // The side is what is left of u.y.
  gpu::LightSlot s = gpu::light_slot(4, {0.5f, 0.75f + 0.25f / 256.0f});
  EXPECT_EQ(s.slot, 2u);
  EXPECT_NEAR(s.side, 0.25f, 1e-6f);
}

// --- Points on a triangle -----------------------------------------------------

// The 64 sub-triangles of an 8 x 8 barycentric grid have equal areas: the
// points fall into each equally often (chi-square), found from the point's
// position, so triangle_point is checked with the barycentrics.
TEST(LightDistribution, TrianglePointsAreUniform) {
  glm::vec3 v0(0.3f, -1.0f, 2.0f), v1(4.0f, 0.5f, 1.0f), v2(-0.5f, 3.0f, -1.5f);
  glm::dvec3 e1 = glm::dvec3(v1 - v0), e2 = glm::dvec3(v2 - v0);
  double a11 = glm::dot(e1, e1), a12 = glm::dot(e1, e2), a22 = glm::dot(e2, e2), det = a11 * a22 - a12 * a12;
  const int m = 8;
  std::map<int, double> count;
  std::mt19937 rng(6);
  const int samples = 64 * 400;
  for (int k = 0; k < samples; ++k) {
    glm::vec2 b = gpu::triangle_sample_barycentrics(random_u(rng));
    ASSERT_TRUE(b.x >= 0.0f && b.y >= 0.0f && b.x + b.y <= 1.0f) << b.x << " " << b.y;
    glm::dvec3 q = glm::dvec3(gpu::triangle_point(v0, v1, v2, b)) - glm::dvec3(v0);
    double r1 = glm::dot(q, e1), r2 = glm::dot(q, e2);
    double b1 = (a22 * r1 - a12 * r2) / det, b2 = (a11 * r2 - a12 * r1) / det;
    ASSERT_NEAR(b1, b.x, 1e-5);
    ASSERT_NEAR(b2, b.y, 1e-5);
    int i = std::min(int(b1 * m), m - 1), j = std::min(int(b2 * m), m - 1);
    bool upper = b1 * m - i + (b2 * m - j) > 1.0;
    count[(i * m + j) * 2 + upper] += 1;
  }
  ASSERT_LE(count.size(), size_t(m * m));
  double e = double(samples) / (m * m), chi2 = 0;
  for (int i = 0; i < m; ++i)
    for (int j = 0; i + j < m; ++j)
      for (int upper = 0; upper < (i + j < m - 1 ? 2 : 1); ++upper) {
        double c = count.count((i * m + j) * 2 + upper) ? count[(i * m + j) * 2 + upper] : 0.0;
        chi2 += (c - e) * (c - e) / e;
      }
  EXPECT_LT(chi2, chi_square_limit(m * m - 1));
  EXPECT_NEAR(gpu::triangle_area(glm::vec3(0), glm::vec3(2, 0, 0), glm::vec3(0, 3, 0)), 3.0f, 1e-6f);
}

// --- Area to solid angle --------------------------------------------------------

bool ray_hits_triangle(glm::dvec3 o, glm::dvec3 d, glm::dvec3 v0, glm::dvec3 v1, glm::dvec3 v2) {
  glm::dvec3 e1 = v1 - v0, e2 = v2 - v0, pv = glm::cross(d, e2);
  double det = glm::dot(e1, pv);
  if (std::abs(det) < 1e-300) return false;
  glm::dvec3 tv = o - v0;
  double u = glm::dot(tv, pv) / det;
  glm::dvec3 qv = glm::cross(tv, e1);
  double v = glm::dot(d, qv) / det, t = glm::dot(e2, qv) / det;
  return u >= 0 && v >= 0 && u + v <= 1 && t > 0;
}

// Seen from p, the triangle covers a solid angle Omega. Brute force: a fine
// (phi, cos) grid over a cap around the triangle, counting the directions
// that hit it, gives Omega and the integral of f(w) = 1 + 3 (w . a)^2 over
// those directions. Sampling points uniformly by area and converting the
// density to solid angle, the estimates of the same (mean of f / pdf_sa)
// agree within 0.5%.
TEST(LightDistribution, AreaToSolidAnglePdfMatchesBruteForce) {
  glm::dvec3 p(0.2, -0.3, 0.1);
  glm::vec3 v0(1.0f, 0.2f, 2.0f), v1(-0.6f, 1.1f, 1.4f), v2(0.1f, -0.9f, 1.0f);
  glm::dvec3 a = glm::normalize(glm::dvec3(1, 2, 0.5));
  auto f = [&](glm::dvec3 w) { return 1.0 + 3.0 * glm::dot(w, a) * glm::dot(w, a); };
  glm::dvec3 dv[3] = {glm::dvec3(v0) - p, glm::dvec3(v1) - p, glm::dvec3(v2) - p};
  glm::dvec3 axis = glm::normalize(glm::normalize(dv[0]) + glm::normalize(dv[1]) + glm::normalize(dv[2]));
  double cap_cos = 1;
  for (const glm::dvec3& d : dv) cap_cos = std::min(cap_cos, glm::dot(glm::normalize(d), axis));
  cap_cos -= 0.01;  // a little margin
  ASSERT_GT(cap_cos, 0.0) << "the cap must stay below 90 degrees";
  glm::dvec3 t = glm::normalize(glm::cross(axis, std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  glm::dvec3 s = glm::cross(axis, t);
  const int nz = 1500, nphi = 3000;
  const double cell = (1.0 - cap_cos) / nz * (2.0 * PI / nphi);
  double omega = 0, integral = 0;
  for (int i = 0; i < nz; ++i) {
    double z = cap_cos + (i + 0.5) * (1.0 - cap_cos) / nz, r = std::sqrt(1 - z * z);
    for (int j = 0; j < nphi; ++j) {
      double phi = (j + 0.5) * 2.0 * PI / nphi;
      glm::dvec3 w = z * axis + r * std::cos(phi) * t + r * std::sin(phi) * s;
      if (!ray_hits_triangle(p, w, v0, v1, v2)) continue;
      omega += cell;
      integral += f(w) * cell;
    }
  }
  // Area sampling.
  const float area = gpu::triangle_area(v0, v1, v2);
  glm::vec3 n = glm::normalize(glm::cross(v1 - v0, v2 - v0));
  std::mt19937 rng(12);
  const int samples = 1000000;
  double est_omega = 0, est_integral = 0;
  for (int k = 0; k < samples; ++k) {
    glm::vec3 q = gpu::triangle_point(v0, v1, v2, gpu::triangle_sample_barycentrics(random_u(rng)));
    glm::vec3 d = q - glm::vec3(p);
    float dist2 = glm::dot(d, d);
    float cos_light = glm::dot(n, d) / std::sqrt(dist2);
    float pdf = gpu::pdf_area_to_solid_angle(1.0f / area, dist2, cos_light);
    ASSERT_GT(pdf, 0.0f);
    est_omega += 1.0 / pdf;
    est_integral += f(glm::normalize(glm::dvec3(d))) / pdf;
  }
  est_omega /= samples;
  est_integral /= samples;
  std::printf("solid angle: brute force %.6f, area sampling %.6f\n", omega, est_omega);
  EXPECT_NEAR(est_omega, omega, 0.005 * omega);
  EXPECT_NEAR(est_integral, integral, 0.005 * integral);
}

TEST(LightDistribution, SolidAnglePdfGuards) {
  EXPECT_FLOAT_EQ(gpu::pdf_area_to_solid_angle(0.5f, 4.0f, -0.5f), 4.0f) << "either side";
  EXPECT_FLOAT_EQ(gpu::pdf_area_to_solid_angle(0.5f, 4.0f, 0.5f), 4.0f);
  EXPECT_EQ(gpu::pdf_area_to_solid_angle(1.0f, 1.0f, 0.0f), 0.0f) << "edge-on";
  EXPECT_EQ(gpu::pdf_area_to_solid_angle(1.0f, 1.0f, -0.0f), 0.0f);
  EXPECT_EQ(gpu::pdf_area_to_solid_angle(1.0f, 0.0f, 1.0f), 0.0f) << "coincident";
  EXPECT_EQ(gpu::pdf_area_to_solid_angle(1.0f, 1.0f, NAN), 0.0f);
  EXPECT_EQ(gpu::pdf_area_to_solid_angle(1.0f, NAN, 1.0f), 0.0f);
  EXPECT_EQ(gpu::pdf_area_to_solid_angle(1e30f, 1e30f, 1e-30f), 0.0f) << "overflow";
}

}  // namespace
}  // namespace vkrt
