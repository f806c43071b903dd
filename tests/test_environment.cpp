// Environment maps (shaders/shared/environment.h, host/render/environment.cpp)
// and Radiance .hdr files (host/image/hdr.cpp): the direction <-> uv mapping
// and its conventions, sampling against the radiance (chi-square), the pdf
// against the sphere, the importance-sampled integral against the sum over
// texels, the degenerate skies, and every error naming the file.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "check.hpp"
#include "image/image.hpp"
#include "render/environment.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using test::temp_path;
const double PI = 3.14159265358979323846;

// The upper 1e-6 quantile of chi-square with `dof` degrees of freedom
// (Wilson-Hilferty), so that a correct sampler fails about once in 10^6.
double chi_square_limit(int dof) {
  double a = 2.0 / (9.0 * dof), z = 4.7534;
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

using test::expect_error;

glm::vec2 random_u(std::mt19937& rng) { return {gpu::unit_float(rng()), gpu::unit_float(rng())}; }

glm::vec3 random_dir(std::mt19937& rng) {
  glm::vec2 u = random_u(rng);
  float z = 1.0f - 2.0f * u.x, r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = float(2.0 * PI) * u.y;
  return {r * std::cos(phi), z, r * std::sin(phi)};
}

// Random RGB radiance in [lo, hi) per channel; `zeros` texels (and row
// `black_row` when >= 0) set to 0.
Image random_map(uint32_t w, uint32_t h, uint32_t seed, float lo, float hi, int zeros = 0, int black_row = -1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> d(lo, hi);
  Image image{w, h, std::vector<glm::vec4>(size_t(w) * h)};
  for (glm::vec4& p : image.pixels) p = {d(rng), d(rng), d(rng), 1.0f};
  for (int k = 0; k < zeros; ++k) image.pixels[rng() % image.pixels.size()] = glm::vec4(0, 0, 0, 1);
  if (black_row >= 0)
    for (uint32_t i = 0; i < w; ++i) image.pixels[size_t(black_row) * w + i] = glm::vec4(0, 0, 0, 1);
  return image;
}

// The exact solid angle of a texel of row j.
double texel_solid_angle(uint32_t w, uint32_t h, uint32_t j) {
  return 2.0 * PI / w * (std::cos(PI * j / h) - std::cos(PI * (j + 1) / h));
}

double lum(glm::vec3 c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// --- The mapping -------------------------------------------------------------

TEST(Environment, MappingConventions) {
  auto uv = [](glm::vec3 d) { return gpu::env_dir_to_uv(d); };
  EXPECT_NEAR(uv({0, 0, -1}).x, 0.5f, 1e-6f);  // -Z at the centre
  EXPECT_NEAR(uv({0, 0, -1}).y, 0.5f, 1e-6f);
  EXPECT_NEAR(uv({1, 0, 0}).x, 0.75f, 1e-6f);  // +X to the right of -Z
  EXPECT_NEAR(uv({-1, 0, 0}).x, 0.25f, 1e-6f);
  float seam = uv({0, 0, 1}).x;  // +Z on the seam
  EXPECT_TRUE(std::abs(seam) < 1e-6f || std::abs(seam - 1.0f) < 1e-6f) << seam;
  EXPECT_EQ(uv({0, 1, 0}).y, 0.0f);  // +Y the top row
  EXPECT_NEAR(uv({0, -1, 0}).y, 1.0f, 1e-6f);
  EXPECT_EQ(uv({0, 1, 0}).x, 0.5f);  // no longitude on the axis
  EXPECT_NEAR(uv({0, 0.5f, -0.5f}).y, 0.25f, 1e-6f);
  EXPECT_EQ(uv({0, 0, -3}), uv({0, 0, -1})) << "any length";
  // The inverse.
  glm::vec3 d = gpu::env_uv_to_dir({0.75f, 0.5f});
  EXPECT_NEAR(d.x, 1.0f, 1e-6f);
  EXPECT_NEAR(gpu::env_uv_to_dir({0.5f, 0.0f}).y, 1.0f, 1e-6f);
}

TEST(Environment, DirectionToUvToDirectionRoundTrips) {
  std::mt19937 rng(3);
  std::vector<glm::vec3> dirs;
  for (int k = 0; k < 100000; ++k) dirs.push_back(random_dir(rng));
  // Poles, near poles, the seam (x = +-0 and tiny, z > 0) and the axes.
  for (glm::vec3 d : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(1e-7f, 1, 0), glm::vec3(0, -1, -1e-6f),
                      glm::vec3(3e-4f, 1, 2e-4f), glm::vec3(0, 0, 1), glm::vec3(-0.0f, 0.3f, 1), glm::vec3(1e-7f, 0, 1),
                      glm::vec3(-1e-7f, 0, 1), glm::vec3(-1e-7f, -0.9f, 0.1f), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1)})
    dirs.push_back(glm::normalize(d));
  for (const glm::vec3& d : dirs) {
    glm::vec2 uv = gpu::env_dir_to_uv(d);
    ASSERT_TRUE(uv.x >= 0.0f && uv.x <= 1.0f && uv.y >= 0.0f && uv.y <= 1.0f) << uv.x << " " << uv.y;
    glm::vec3 back = gpu::env_uv_to_dir(uv);
    ASSERT_LT(glm::length(back - d), 1e-5f) << d.x << " " << d.y << " " << d.z;
  }
  // uv -> dir -> uv away from the seam and the poles (where u is not defined).
  for (int k = 0; k < 10000; ++k) {
    glm::vec2 uv = 0.001f + 0.998f * random_u(rng);
    glm::vec2 back = gpu::env_dir_to_uv(gpu::env_uv_to_dir(uv));
    ASSERT_LT(glm::length(back - uv), 1e-5f) << uv.x << " " << uv.y;
  }
}

TEST(Environment, RadianceIsTheNearestTexel) {
  Image image = random_map(8, 4, 1, 0.0f, 1.0f);
  EnvironmentMap env = make_environment(image, "random");
  for (uint32_t j = 0; j < 4; ++j)
    for (uint32_t i = 0; i < 8; ++i)
      for (glm::vec2 f : {glm::vec2(0.5f), glm::vec2(0.01f, 0.99f), glm::vec2(0.99f, 0.02f)}) {
        glm::vec3 dir = gpu::env_uv_to_dir({(i + f.x) / 8.0f, (j + f.y) / 4.0f});
        EXPECT_EQ(env.radiance(dir), glm::vec3(image.at(i, j))) << i << " " << j;
        EXPECT_EQ(env.radiance(3.0f * dir), glm::vec3(image.at(i, j)));
      }
  EXPECT_EQ(env.radiance({0, 1, 0}), glm::vec3(image.at(4, 0)));  // pole: u = 0.5
  EXPECT_EQ(env.radiance({0, -1, 0}), glm::vec3(image.at(4, 3)));
  EXPECT_EQ(env.radiance({NAN, 0, 0}), glm::vec3(image.at(4, 2))) << "NaN stays inside";
}

// --- Sampling ----------------------------------------------------------------

// Texels drawn by sample() against luminance * solid angle; the direction's
// own texel is counted, so the direction is checked as well as the index.
TEST(Environment, SamplingFollowsTheRadiance) {
  const uint32_t w = 16, h = 8;
  Image image = random_map(w, h, 11, 0.05f, 2.0f, 5, 3);
  image.pixels[size_t(1) * w + 7] = glm::vec4(40.0f, 30.0f, 20.0f, 1.0f);  // a small sun
  EnvironmentMap env = make_environment(image, "random");
  std::vector<double> p(w * h);
  double total = 0;
  for (uint32_t j = 0; j < h; ++j)
    for (uint32_t i = 0; i < w; ++i) total += p[j * w + i] = lum(image.at(i, j)) * texel_solid_angle(w, h, j);
  double min_p = 1;
  for (double& q : p) {
    q /= total;
    if (q > 0) min_p = std::min(min_p, q);
  }
  const size_t n = size_t(std::ceil(50.0 / min_p));
  std::vector<double> count(w * h);
  std::mt19937 rng(5);
  size_t texel_mismatch = 0;
  for (size_t k = 0; k < n; ++k) {
    EnvSample s = env.sample(random_u(rng));
    ASSERT_NEAR(glm::length(s.dir), 1.0f, 1e-5f);
    ASSERT_GT(s.pdf, 0.0f);
    uint32_t t = gpu::env_texel_index(env.info, s.dir);
    count[t] += 1;
    if (t != s.texel) {
      ++texel_mismatch;  // only on a texel's edge, by rounding
      continue;
    }
    ASSERT_NEAR(s.pdf, env.pdf(s.dir), 1e-5f * s.pdf);
    ASSERT_EQ(s.radiance, glm::vec3(image.pixels[t]));
  }
  EXPECT_LT(texel_mismatch, n / 10000 + 1);
  double chi2 = 0;
  int cells = 0;
  for (size_t t = 0; t < p.size(); ++t) {
    if (p[t] == 0) {
      EXPECT_EQ(count[t], 0) << "texel " << t << " is black";
      continue;
    }
    double e = p[t] * n;
    ASSERT_GE(e, 50.0 - 1e-9);
    chi2 += (count[t] - e) * (count[t] - e) / e;
    ++cells;
  }
  EXPECT_LT(chi2, chi_square_limit(cells - 1)) << n << " samples over " << cells << " texels";
}

// Within a texel the direction is uniform per solid angle: over a 2 x 2
// map, the cosine of the polar angle of the samples of each texel is uniform
// between the row's bounds (a histogram in cos theta, chi-square).
TEST(Environment, SamplesAreUniformInsideTheirTexel) {
  EnvironmentMap env = make_environment(random_map(2, 3, 4, 0.5f, 1.0f), "random");
  const int bins = 20;
  std::vector<std::vector<double>> hist(3, std::vector<double>(bins));
  std::mt19937 rng(9);
  for (int k = 0; k < 200000; ++k) {
    EnvSample s = env.sample(random_u(rng));
    uint32_t j = s.texel / 2;
    double c0 = std::cos(PI * j / 3), c1 = std::cos(PI * (j + 1) / 3);
    int b = std::clamp(int((c0 - s.dir.y) / (c0 - c1) * bins), 0, bins - 1);
    hist[j][size_t(b)] += 1;
  }
  for (int j = 0; j < 3; ++j) {
    double n = 0, chi2 = 0;
    for (double c : hist[size_t(j)]) n += c;
    for (double c : hist[size_t(j)]) chi2 += (c - n / bins) * (c - n / bins) / (n / bins);
    EXPECT_LT(chi2, chi_square_limit(bins - 1)) << "row " << j;
  }
}

// Near the poles a row spans a tiny range of cos theta (1.2e-6 at 2048
// rows): the direction of a sample still lies in the texel it was drawn
// from, at both poles, and is unit length.
TEST(Environment, SamplesStayInTheirTexelAtThePoles) {
  for (glm::uvec2 size : {glm::uvec2(1, 2048), glm::uvec2(64, 2048)}) {
    Image image{size.x, size.y, std::vector<glm::vec4>(size_t(size.x) * size.y, glm::vec4(1e-3f, 1e-3f, 1e-3f, 1))};
    for (uint32_t i = 0; i < size.x; ++i) {  // bright first and last rows
      image.pixels[i] = glm::vec4(1e4f);
      image.pixels[size_t(size.y - 1) * size.x + i] = glm::vec4(1e4f);
    }
    EnvironmentMap env = make_environment(image, "poles");
    std::mt19937 rng(13);
    int mismatch = 0, pole_samples = 0;
    for (int k = 0; k < 100000; ++k) {
      EnvSample s = env.sample(random_u(rng));
      ASSERT_NEAR(glm::length(s.dir), 1.0f, 2e-6f);
      uint32_t row = s.texel / size.x;
      if (row != 0 && row != size.y - 1) continue;
      ++pole_samples;
      mismatch += gpu::env_texel_index(env.info, s.dir) != s.texel;
    }
    EXPECT_GT(pole_samples, 90000);
    EXPECT_LT(mismatch, 10) << size.x << "x" << size.y;
  }
}

// The pdf over the sphere, by a midpoint rule in (phi, cos theta) whose phi
// cells line up with the texel columns, and exactly as the sum over texels
// of pdf * solid angle.
TEST(Environment, PdfIntegratesToOneOverTheSphere) {
  for (uint32_t seed : {1u, 2u}) {
    const uint32_t w = 16, h = 8;
    EnvironmentMap env = make_environment(random_map(w, h, seed, 0.0f, 3.0f, 10, 5), "random");
    const int nphi = 1024, nz = 2048;
    double sum = 0;
    for (int a = 0; a < nz; ++a) {
      double z = 1.0 - (a + 0.5) * 2.0 / nz, r = std::sqrt(1 - z * z);
      for (int b = 0; b < nphi; ++b) {
        double phi = -PI + (b + 0.5) * 2.0 * PI / nphi;  // u = 0.5 + phi / 2 pi
        sum += env.pdf(glm::vec3(float(r * std::sin(phi)), float(z), float(-r * std::cos(phi))));
      }
    }
    EXPECT_NEAR(sum * (2.0 * PI / nphi) * (2.0 / nz), 1.0, 2e-3);
    double exact = 0;
    for (uint32_t j = 0; j < h; ++j)
      for (uint32_t i = 0; i < w; ++i)
        exact += env.pdf(gpu::env_uv_to_dir({(i + 0.5f) / w, (j + 0.5f) / h})) * texel_solid_angle(w, h, j);
    EXPECT_NEAR(exact, 1.0, 1e-5);
  }
}

// The integral of radiance over the sphere: the importance-sampled estimate
// (mean of radiance / pdf) against the sum of radiance * solid angle.
TEST(Environment, ImportanceSampledIntegralEqualsTheSumOverTexels) {
  const uint32_t w = 32, h = 16;
  Image image = random_map(w, h, 21, 0.0f, 1.0f, 20);
  image.pixels[size_t(2) * w + 9] = glm::vec4(300.0f, 200.0f, 100.0f, 1.0f);  // a sun near the top
  image.pixels[size_t(15) * w + 0] = glm::vec4(5.0f, 0.0f, 9.0f, 1.0f);       // bright, at the bottom pole
  EnvironmentMap env = make_environment(image, "random");
  glm::dvec3 exact(0);
  for (uint32_t j = 0; j < h; ++j)
    for (uint32_t i = 0; i < w; ++i) exact += glm::dvec3(glm::vec3(image.at(i, j))) * texel_solid_angle(w, h, j);
  std::mt19937 rng(8);
  glm::dvec3 sum(0);
  const int n = 400000;
  for (int k = 0; k < n; ++k) {
    EnvSample s = env.sample(random_u(rng));
    sum += glm::dvec3(s.radiance) / double(s.pdf);
  }
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c] / n, exact[c], 0.01 * exact[c]) << "channel " << c;
  EXPECT_NEAR(env.info.power, lum(glm::vec3(exact)), 1e-4 * lum(glm::vec3(exact)));
}

TEST(Environment, ConstantMapHasPdfOneOverFourPiEverywhere) {
  const float inv_4pi = float(1.0 / (4.0 * PI));
  for (const Image& image : {constant_sky({0.3f, 0.5f, 0.7f}), Image{8, 4, std::vector<glm::vec4>(32, glm::vec4(2))}}) {
    EnvironmentMap env = make_environment(image, "constant");
    std::mt19937 rng(4);
    for (int k = 0; k < 10000; ++k) {
      glm::vec3 d = random_dir(rng);
      ASSERT_NEAR(env.pdf(d), inv_4pi, 1e-5f * inv_4pi);
      EnvSample s = env.sample(random_u(rng));
      ASSERT_NEAR(s.pdf, inv_4pi, 1e-5f * inv_4pi);
      ASSERT_EQ(s.radiance, glm::vec3(image.pixels[0]));
    }
    for (glm::vec3 d : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1)})
      EXPECT_NEAR(env.pdf(d), inv_4pi, 1e-5f * inv_4pi);
    EXPECT_NEAR(env.info.power, 4.0 * PI * lum(glm::vec3(image.pixels[0])), 1e-4);
  }
}

// A 1 x N gradient: radiance by row; the pdf follows luminance per solid
// angle; samples at the poles stay finite.
TEST(Environment, GradientSkyIsAOneColumnMap) {
  Image sky = gradient_sky({0.2f, 0.4f, 1.0f}, {0.3f, 0.2f, 0.1f}, 16);
  ASSERT_EQ(sky.width, 1u);
  ASSERT_EQ(sky.height, 16u);
  EXPECT_NEAR(sky.pixels[0].z, 1.0f - 0.9f / 32.0f, 1e-6f);
  EnvironmentMap env = make_environment(sky, "gradient");
  EXPECT_EQ(env.radiance({0, 1, 0}), glm::vec3(sky.pixels[0]));
  EXPECT_EQ(env.radiance({0, -1, 0}), glm::vec3(sky.pixels[15]));
  EXPECT_EQ(env.radiance({0.3f, 0.0001f, 1}), glm::vec3(sky.pixels[7]));
  double total = 0;
  for (uint32_t j = 0; j < 16; ++j) total += lum(glm::vec3(sky.pixels[j])) * texel_solid_angle(1, 16, j);
  for (uint32_t j = 0; j < 16; ++j) {
    glm::vec3 d = gpu::env_uv_to_dir({0.3f, (j + 0.5f) / 16.0f});
    EXPECT_NEAR(env.pdf(d), lum(glm::vec3(sky.pixels[j])) / total, 1e-5 * env.pdf(d)) << "row " << j;
  }
  std::mt19937 rng(2);
  for (int k = 0; k < 10000; ++k) ASSERT_TRUE(std::isfinite(env.sample(random_u(rng)).pdf));
  EnvSample top = env.sample({0.5f, 0.0f});
  EXPECT_NEAR(top.dir.y, 1.0f, 1e-6f);
  EXPECT_EQ(top.texel, 0u);
}

TEST(Environment, BlackMapIsSampledUniformlyWithPowerZero) {
  EnvironmentMap env = make_environment(Image{4, 2, std::vector<glm::vec4>(8, glm::vec4(0, 0, 0, 1))}, "black");
  EXPECT_EQ(env.info.power, 0.0f);
  std::mt19937 rng(1);
  for (int k = 0; k < 1000; ++k) {
    EnvSample s = env.sample(random_u(rng));
    ASSERT_NEAR(s.pdf, 1.0 / (4 * PI), 1e-6);
    ASSERT_EQ(s.radiance, glm::vec3(0));
  }
}

// The uv-to-solid-angle Jacobian: a uniform density over uv integrates to 1
// over the sphere; 0 at the poles.
TEST(Environment, UvDensityToSolidAngle) {
  const int n = 4096;
  double sum = 0;
  for (int a = 0; a < n; ++a) {
    double theta = (a + 0.5) * PI / n;  // d omega = sin theta dtheta dphi
    sum += gpu::env_pdf_uv_to_solid_angle(1.0f, float(std::sin(theta))) * std::sin(theta) * (PI / n) * 2.0 * PI;
  }
  EXPECT_NEAR(sum, 1.0, 1e-5);
  EXPECT_EQ(gpu::env_pdf_uv_to_solid_angle(1.0f, 0.0f), 0.0f);
  EXPECT_EQ(gpu::env_pdf_uv_to_solid_angle(1.0f, -1e-9f), 0.0f);
}

// Tables: sizes, CDFs from 0 to 1, non-decreasing.
TEST(Environment, TablesHaveTheDocumentedLayout) {
  EnvironmentMap env = make_environment(random_map(5, 3, 7, 0.0f, 1.0f, 3, 1), "random");
  ASSERT_EQ(env.marginal_cdf.size(), 4u);
  ASSERT_EQ(env.conditional_cdf.size(), 3u * 6u);
  ASSERT_EQ(env.texels.size(), 15u);
  EXPECT_EQ(env.marginal_cdf.front(), 0.0f);
  EXPECT_EQ(env.marginal_cdf.back(), 1.0f);
  EXPECT_EQ(env.marginal_cdf[2], env.marginal_cdf[1]) << "row 1 is black";
  for (uint32_t j = 0; j < 3; ++j) {
    EXPECT_EQ(env.conditional_cdf[j * 6], 0.0f);
    EXPECT_EQ(env.conditional_cdf[j * 6 + 5], 1.0f);
    for (uint32_t i = 0; i < 5; ++i) EXPECT_LE(env.conditional_cdf[j * 6 + i], env.conditional_cdf[j * 6 + i + 1]);
  }
}

// --- Errors --------------------------------------------------------------------

TEST(Environment, BadTexelsAreErrorsNamingTheFileAndTexel) {
  Image image = random_map(6, 4, 1, 0.0f, 1.0f);
  image.pixels[size_t(2) * 6 + 3].y = NAN;
  image.pixels[size_t(3) * 6 + 0].x = -1.0f;  // a later bad texel: the first is named
  expect_error([&] { make_environment(image, "sky.exr"); }, {"sky.exr", "texel (3, 2)", "nan", "finite"});
  image.pixels[size_t(2) * 6 + 3].y = INFINITY;
  expect_error([&] { make_environment(image, "sky.exr"); }, {"sky.exr", "texel (3, 2)", "inf"});
  image.pixels[size_t(2) * 6 + 3].y = 0.5f;
  expect_error([&] { make_environment(image, "sky.exr"); }, {"sky.exr", "texel (0, 3)", "-1", "non-negative"});
  image.pixels[size_t(3) * 6 + 0].x = 0.5f;
  image.pixels[0].w = NAN;  // alpha is ignored
  EXPECT_NO_THROW(make_environment(image, "sky.exr"));
  expect_error([&] { make_environment(Image{}, "empty.exr"); }, {"empty.exr", "empty"});
  // The sizes are refused before the texels are looked at.
  expect_error([&] { make_environment(Image{4097, 2048, {}}, "big.exr"); }, {"big.exr", "4097x2048", "too large"});
  expect_error([&] { make_environment(Image{70000, 1, {}}, "wide.hdr"); }, {"wide.hdr", "70000x1", "too large"});
}

TEST(Environment, LoadNamesTheFile) {
  Image image = random_map(4, 2, 1, 0.0f, 1.0f);
  image.pixels[5].z = NAN;
  std::string path = temp_path("nan_sky.exr");
  write_exr(path, image);
  expect_error([&] { load_environment(path); }, {path, "texel (1, 1)", "nan"});
  expect_error([&] { load_environment(temp_path("absent.hdr")); }, {"absent.hdr", "no such file"});
  image.pixels[5].z = 2.0f;
  write_exr(path, image);
  EnvironmentMap env = load_environment(path);
  EXPECT_EQ(env.width(), 4u);
  EXPECT_EQ(env.texels[5].z, 2.0f);
}

// --- Radiance .hdr files ----------------------------------------------------------

std::string rgbe(uint8_t r, uint8_t g, uint8_t b, uint8_t e) { return {char(r), char(g), char(b), char(e)}; }

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

const std::string HEADER = "#?RADIANCE\n# made by hand\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1.0\n\n";

// Flat (RLE-free) scanlines, top row first: value = mantissa * 2^(e - 136).
TEST(HdrFile, ReadsFlatScanlines) {
  std::string path = temp_path("flat.hdr");
  write_bytes(path, HEADER + "-Y 2 +X 3\n" + rgbe(128, 64, 32, 129) + rgbe(0, 0, 0, 0) + rgbe(255, 0, 1, 140) +
                        rgbe(1, 2, 3, 136) + rgbe(200, 100, 50, 128) + rgbe(128, 128, 128, 137));
  for (const Image& image : {read_hdr(path), read_image(path)}) {
    ASSERT_EQ(image.width, 3u);
    ASSERT_EQ(image.height, 2u);
    EXPECT_EQ(image.at(0, 0), glm::vec4(1.0f, 0.5f, 0.25f, 1.0f));
    EXPECT_EQ(image.at(1, 0), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_EQ(image.at(2, 0), glm::vec4(4080.0f, 0.0f, 16.0f, 1.0f));
    EXPECT_EQ(image.at(0, 1), glm::vec4(1.0f, 2.0f, 3.0f, 1.0f));
    EXPECT_EQ(image.at(1, 1), glm::vec4(200.0f / 256, 100.0f / 256, 50.0f / 256, 1.0f));
    EXPECT_EQ(image.at(2, 1), glm::vec4(256.0f, 256.0f, 256.0f, 1.0f));
  }
  std::string upper = temp_path("FLAT.HDR");
  std::filesystem::copy_file(path, upper, std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(read_image(upper).width, 3u) << "the extension is case-insensitive";
  // "#?RGBE" is the other magic line.
  write_bytes(path, "#?RGBE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n" + rgbe(128, 128, 128, 136));
  EXPECT_EQ(read_hdr(path).at(0, 0), glm::vec4(128.0f, 128.0f, 128.0f, 1.0f));
}

// A run-length encoded scanline of width 8, channel by channel: a run for R,
// a dump for G, a run and a dump for B, a run for E.
TEST(HdrFile, ReadsRunLengthScanlines) {
  std::string line = std::string("\x02\x02\x00\x08", 4);
  line += std::string{char(128 + 8), char(128)};                              // R: 8 x 128
  line += std::string{char(8), 0, 16, 32, 48, 64, 80, 96, char(112)};           // G: 8 values
  line += std::string{char(128 + 3), 64} + std::string{char(5), 1, 2, 3, 4, 5};  // B: 3 x 64, then 5 values
  line += std::string{char(128 + 8), char(137)};                               // E: 8 x 137 (2)
  std::string path = temp_path("rle.hdr");
  write_bytes(path, HEADER + "-Y 2 +X 8\n" + line + line);
  Image image = read_hdr(path);
  ASSERT_EQ(image.width, 8u);
  ASSERT_EQ(image.height, 2u);
  for (uint32_t y = 0; y < 2; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      float b = x < 3 ? 64.0f : float(x - 2);
      EXPECT_EQ(image.at(x, y), glm::vec4(256.0f, 32.0f * x, 2.0f * b, 1.0f)) << x << " " << y;
    }
  // Truncated inside the second scanline: stb_image alone would loop for ever.
  std::string whole = HEADER + "-Y 2 +X 8\n" + line + line;
  for (size_t cut : {size_t(3), size_t(10), line.size() - 1}) {
    write_bytes(path, whole.substr(0, whole.size() - cut));
    expect_error([&] { read_hdr(path); }, {path, "truncated", "scanline 1 of 2"});
  }
  std::string zero_count = line;
  zero_count[4] = 0;  // R starts with a count of 0
  write_bytes(path, HEADER + "-Y 1 +X 8\n" + zero_count);
  expect_error([&] { read_hdr(path); }, {path, "run-length", "scanline 0"});
  std::string too_long = line;
  too_long[4] = char(128 + 9);
  write_bytes(path, HEADER + "-Y 1 +X 8\n" + too_long);
  expect_error([&] { read_hdr(path); }, {path, "run-length", "count of 9"});
  std::string flat_second(32, char(1));  // 8 flat texels after an RLE scanline
  write_bytes(path, HEADER + "-Y 2 +X 8\n" + line + flat_second);
  expect_error([&] { read_hdr(path); }, {path, "scanline 1", "not run-length"});
}

TEST(HdrFile, BadFilesAreErrorsNamingTheFile) {
  std::string path = temp_path("bad.hdr");
  expect_error([&] { read_hdr(temp_path("missing.hdr")); }, {"missing.hdr", "no such file"});
  write_bytes(path, "\x89PNG\r\n\x1a\n rest of a png");
  expect_error([&] { read_hdr(path); }, {path, "not a Radiance HDR"});
  write_bytes(path, "");
  expect_error([&] { read_hdr(path); }, {path, "not a Radiance HDR"});
  write_bytes(path, "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n" + rgbe(1, 1, 1, 128));
  expect_error([&] { read_hdr(path); }, {path, "FORMAT=32-bit_rle_rgbe"});
  write_bytes(path, "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n");
  expect_error([&] { read_hdr(path); }, {path, "truncated", "header"});
  write_bytes(path, HEADER + "+Y 1 +X 1\n" + rgbe(1, 1, 1, 128));
  expect_error([&] { read_hdr(path); }, {path, "orientation", "+Y 1 +X 1"});
  write_bytes(path, HEADER + "-Y two +X 1\n" + rgbe(1, 1, 1, 128));
  expect_error([&] { read_hdr(path); }, {path, "resolution line", "-Y two +X 1"});
  write_bytes(path, HEADER + "-Y 0 +X 4\n");
  expect_error([&] { read_hdr(path); }, {path, "size 4x0"});
  write_bytes(path, HEADER + "-Y 3 +X 2\n" + rgbe(1, 1, 1, 128) + rgbe(1, 1, 1, 128) + rgbe(1, 1, 1, 128));
  expect_error([&] { read_hdr(path); }, {path, "truncated", "scanline 1 of 3"});
  expect_error([&] { write_image(path, Image{1, 1, {glm::vec4(1)}}); }, {path, "not supported"});
}

}  // namespace
}  // namespace vkrt
