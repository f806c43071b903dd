// The samplers, filters and texture lookups of the render pass
// (shaders/shared/sampling.h, filter.h, shading.h), on the CPU: the same
// source the shaders compile; the render tests check the GPU against the CPU.
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "filter.h"
#include "sampling.h"
#include "shading.h"

namespace vkrt {
namespace {

using gpu::sample_point;

std::vector<glm::vec2> points(uint32_t sampler, uint32_t spp, glm::uvec2 pixel, uint32_t dim, uint32_t seed = 7) {
  std::vector<glm::vec2> out;
  for (uint32_t k = 0; k < spp; ++k) out.push_back(sample_point(sampler, seed, pixel, k, spp, dim));
  return out;
}

// L2 star discrepancy (Warnock's formula), exact for a point set in [0,1)^2.
double l2_star_discrepancy(const std::vector<glm::vec2>& pts) {
  double n = double(pts.size()), a = 0, b = 0;
  for (const glm::vec2& p : pts) a += (1.0 - double(p.x) * p.x) * (1.0 - double(p.y) * p.y);
  for (const glm::vec2& p : pts)
    for (const glm::vec2& q : pts) b += (1.0 - std::max<double>(p.x, q.x)) * (1.0 - std::max<double>(p.y, q.y));
  return std::sqrt(1.0 / 9.0 - a / (2.0 * n) + b / (n * n));
}

const uint32_t ALL_SAMPLERS[] = {gpu::SAMPLER_RANDOM, gpu::SAMPLER_STRATIFIED, gpu::SAMPLER_R2, gpu::SAMPLER_SOBOL};

TEST(Sampling, PointsLieInTheUnitSquareAndAreDeterministic) {
  for (uint32_t s : ALL_SAMPLERS)
    for (uint32_t spp : {1u, 7u, 64u, 1000u})
      for (uint32_t dim : {0u, 1u, 5u}) {
        std::vector<glm::vec2> a = points(s, spp, {3, 9}, dim), b = points(s, spp, {3, 9}, dim);
        EXPECT_EQ(a, b);
        for (const glm::vec2& p : a) {
          ASSERT_TRUE(p.x >= 0.0f && p.x < 1.0f && p.y >= 0.0f && p.y < 1.0f) << s << " " << p.x << " " << p.y;
        }
        if (spp > 1) EXPECT_NE(a, points(s, spp, {3, 9}, dim, 8)) << "the seed changes the points";
      }
}

// A stratum's largest jitter, (nx - 1 + (1 - 2^-24)) / nx, rounds to 1 in
// float for nx >= 2: the sampler keeps it below 1.
TEST(Sampling, StratifiedPointsStayBelowOne) {
  float largest_jitter = gpu::unit_float(0xffffffffu);
  for (uint32_t spp : {4u, 9u, 12u, 1024u}) {
    uint32_t nx = gpu::strata_columns(spp), ny = spp / nx;
    ASSERT_EQ((float(nx) - 1.0f + largest_jitter) / float(nx), 1.0f) << "the rounding this guards against";
    glm::vec2 p = gpu::stratum_point(spp - 1, nx, ny, glm::vec2(largest_jitter));
    EXPECT_LT(p.x, 1.0f);
    EXPECT_LT(p.y, 1.0f);
    EXPECT_GT(p.x, 1.0f - 1e-6f);
  }
}

TEST(Sampling, StratifiedHasOnePointPerStratumForAnyCount) {
  for (uint32_t spp : {1u, 2u, 3u, 5u, 7u, 12u, 16u, 17u, 30u, 64u, 100u}) {
    uint32_t nx = gpu::strata_columns(spp), ny = spp / nx;
    ASSERT_EQ(nx * ny, spp);
    ASSERT_LE(nx, ny);
    for (uint32_t dim : {0u, 1u, 2u})
      for (glm::uvec2 pixel : {glm::uvec2(0, 0), glm::uvec2(17, 4)}) {
        std::set<uint32_t> strata;
        for (const glm::vec2& p : points(gpu::SAMPLER_STRATIFIED, spp, pixel, dim))
          strata.insert(uint32_t(p.y * float(ny)) * nx + uint32_t(p.x * float(nx)));
        EXPECT_EQ(strata.size(), spp) << "spp " << spp << " dim " << dim;
      }
  }
}

TEST(Sampling, PermutationIsABijection) {
  for (uint32_t n : {1u, 2u, 3u, 10u, 64u, 1000u})
    for (uint32_t p : {0u, 0x1234567u, 0xfffffffeu, 0xffffffffu}) {  // i + p would wrap for the last two
      std::set<uint32_t> seen;
      for (uint32_t i = 0; i < n; ++i) seen.insert(gpu::permute_index(i, n, p));
      EXPECT_EQ(seen.size(), n) << "n " << n << " p " << p;
      EXPECT_LT(*seen.rbegin(), n);
    }
}

// At 64 points, averaged over pixels, R2 and Sobol (and stratified) have a
// lower discrepancy than independent random points.
TEST(Sampling, LowDiscrepancySamplersBeatRandomAt64Points) {
  auto mean_discrepancy = [](uint32_t sampler, uint32_t dim) {
    double sum = 0;
    for (uint32_t i = 0; i < 32; ++i) sum += l2_star_discrepancy(points(sampler, 64, {i, 3 * i + 1}, dim));
    return sum / 32;
  };
  for (uint32_t dim : {0u, 1u}) {
    double random = mean_discrepancy(gpu::SAMPLER_RANDOM, dim);
    for (uint32_t s : {gpu::SAMPLER_STRATIFIED, gpu::SAMPLER_R2, gpu::SAMPLER_SOBOL}) {
      double d = mean_discrepancy(s, dim);
      EXPECT_LT(d, 0.6 * random) << "sampler " << s << " dim " << dim << ": " << d << " vs random " << random;
    }
  }
}

// Sobol with Owen scrambling: every 2^m points form a (0, m, 2)-net, one
// point in every elementary interval of area 2^-m.
TEST(Sampling, SobolIsANetAtPowersOfTwo) {
  for (uint32_t m : {2u, 4u, 6u}) {
    uint32_t n = 1u << m;
    std::vector<glm::vec2> pts = points(gpu::SAMPLER_SOBOL, n, {5, 6}, 0);
    for (uint32_t bx = 0; bx <= m; ++bx) {
      uint32_t cx = 1u << bx, cy = 1u << (m - bx);
      std::set<uint32_t> cells;
      for (const glm::vec2& p : pts) cells.insert(uint32_t(p.y * float(cy)) * cx + uint32_t(p.x * float(cx)));
      EXPECT_EQ(cells.size(), n) << "m " << m << " split " << cx << "x" << cy;
    }
  }
}

TEST(Filter, EachFilterIntegratesToOne) {
  for (uint32_t f : {gpu::FILTER_BOX, gpu::FILTER_TENT, gpu::FILTER_GAUSSIAN}) {
    float r = gpu::filter_radius(f);
    const int steps = 20000;
    double sum = 0;
    for (int i = 0; i < steps; ++i) {
      float x = -r + (float(i) + 0.5f) * (2.0f * r / float(steps));
      sum += gpu::filter_1d(f, x);
    }
    double integral = sum * 2.0 * r / steps;
    EXPECT_NEAR(integral, 1.0, 1e-4) << "filter " << f;
    EXPECT_EQ(gpu::filter_1d(f, r * 1.01f), 0.0f);
    EXPECT_GT(gpu::filter_weight(f, glm::vec2(r, r)), 0.0f) << "never zero";
  }
}

// Texel coordinates outside [0, 4) through each glTF wrap mode.
TEST(Texture, WrapModesFollowGltf) {
  EXPECT_EQ(gpu::wrap_texel(-1, 4, gpu::WRAP_REPEAT), 3u);
  EXPECT_EQ(gpu::wrap_texel(5, 4, gpu::WRAP_REPEAT), 1u);
  EXPECT_EQ(gpu::wrap_texel(-1, 4, gpu::WRAP_CLAMP_TO_EDGE), 0u);
  EXPECT_EQ(gpu::wrap_texel(9, 4, gpu::WRAP_CLAMP_TO_EDGE), 3u);
  EXPECT_EQ(gpu::wrap_texel(-1, 4, gpu::WRAP_MIRRORED_REPEAT), 0u);
  EXPECT_EQ(gpu::wrap_texel(4, 4, gpu::WRAP_MIRRORED_REPEAT), 3u);
  EXPECT_EQ(gpu::wrap_texel(-5, 4, gpu::WRAP_MIRRORED_REPEAT), 3u);
  EXPECT_EQ(gpu::wrap_texel(8, 4, gpu::WRAP_MIRRORED_REPEAT), 0u);
}

TEST(Texture, BilinearTapsAtTexelCentresAreExact) {
  gpu::GpuTexture tex{100, 4, 2, gpu::WRAP_REPEAT | gpu::WRAP_REPEAT << 16};
  // The centre of texel (1, 1): uv = (1.5 / 4, 1.5 / 2).
  gpu::TextureTaps t = gpu::texture_taps(tex, glm::vec2(1.5f / 4.0f, 1.5f / 2.0f));
  EXPECT_EQ(t.texels.x, 100u + 1 * 4 + 1);
  EXPECT_EQ(t.frac, glm::vec2(0.0f));
  // Half way between texel 3 and (wrapped) texel 0 of the top row.
  t = gpu::texture_taps(tex, glm::vec2(1.0f, 0.25f));
  EXPECT_EQ(t.texels.x, 100u + 3);
  EXPECT_EQ(t.texels.y, 100u + 0);
  EXPECT_FLOAT_EQ(t.frac.x, 0.5f);
  // NaN coordinates stay inside the texture.
  t = gpu::texture_taps(tex, glm::vec2(NAN, NAN));
  EXPECT_LT(t.texels.w, 108u);
  EXPECT_NEAR(gpu::unpack_srgb8(0xff8000ffu).x, 1.0f, 1e-6);
  EXPECT_NEAR(gpu::unpack_srgb8(0xff0080ffu).y, 0.2158605f, 1e-5);
}

// Wächter & Binder: the offset point lies strictly on the normal's side, by
// a small amount, near the origin and far from it.
TEST(Offset, MovesOffTheSurfaceByAFewUlps) {
  glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f));
  for (glm::vec3 p : {glm::vec3(0.0f), glm::vec3(1e-3f, -2e-3f, 0.0f), glm::vec3(1.0f, 2.0f, 3.0f),
                      glm::vec3(1e5f, 1e5f, 0.0f), glm::vec3(-3e6f, 1e4f, -7e5f)}) {
    glm::vec3 q = gpu::offset_ray(p, n);
    double along = glm::dot(glm::dvec3(q) - glm::dvec3(p), glm::dvec3(n));
    EXPECT_GT(along, 0.0);
    double scale = std::max(1.0, double(glm::length(p)));
    EXPECT_LT(glm::length(glm::dvec3(q) - glm::dvec3(p)), 1e-3 * scale);
  }
}

}  // namespace
}  // namespace vkrt
