// The glTF 2.0 BRDF of shaders/shared/bsdf.h on the CPU (the same source the
// shaders compile): energy in a white furnace, the pdf's normalisation, the
// sampler against its pdf, reciprocity, values from Appendix B by hand,
// finite results at degenerate inputs, and the power heuristic.
//
// Quadratures run in double over a theta grid that resolves a GGX lobe of
// alpha down to 2.5e-3 (integrate_cap); random numbers come from the hash of
// sampling.h, so every test is deterministic.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "bsdf.h"
#include "sampling.h"
#include "shading.h"

namespace vkrt {
namespace {

using glm::dvec3;
using glm::vec2;
using glm::vec3;
using gpu::BsdfInput;
using gpu::BsdfSample;

constexpr double PI = 3.14159265358979323846;
constexpr float INF = std::numeric_limits<float>::infinity();

BsdfInput material(vec3 base, float metallic, float roughness) {
  BsdfInput m;
  m.base_color = base;
  m.metallic = metallic;
  m.roughness = roughness;
  return m;
}

// The direction theta degrees from the normal, in the x-z plane.
vec3 view(float degrees) {
  float t = glm::radians(degrees);
  return vec3(std::sin(t), 0.0f, std::cos(t));
}

float random01(uint32_t seed, uint32_t i) { return gpu::unit_float(gpu::hash_combine(seed, i)); }

bool finite(vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// ∫ fn(w) dw over the cap theta <= theta_max about the unit axis. The theta
// grid has two pieces of ns midpoints each: [0, theta1] through theta =
// atan(width tan(s)), which puts half the points within a few `width` of the
// axis (a GGX lobe of alpha = width has its mass there), and [theta1,
// theta_max] uniform, theta1 = min(atan(10 width), theta_max / 2). nphi
// midpoints in azimuth.
template <class Fn>
double integrate_cap(dvec3 axis, double width, double theta_max, int ns, int nphi, Fn fn) {
  dvec3 t = std::abs(axis.z) < 0.9 ? glm::normalize(glm::cross(axis, dvec3(0, 0, 1)))
                                   : glm::normalize(glm::cross(axis, dvec3(1, 0, 0)));
  dvec3 b = glm::cross(axis, t);
  double theta1 = std::min(std::atan(10.0 * width), 0.5 * theta_max);
  double s_max = std::atan(std::tan(theta1) / width);
  double sum = 0.0;
  for (int piece = 0; piece < 2; ++piece)
    for (int i = 0; i < ns; ++i) {
      double s = (i + 0.5) / ns, theta, dtheta;
      if (piece == 0) {
        double ts = std::tan(s * s_max), c = std::cos(s * s_max);
        theta = std::atan(width * ts);
        dtheta = width * s_max / (c * c) / (1.0 + width * width * ts * ts) / ns;
      } else {
        theta = theta1 + s * (theta_max - theta1);
        dtheta = (theta_max - theta1) / ns;
      }
      double ring = 0.0;
      for (int j = 0; j < nphi; ++j) {
        double phi = (j + 0.5) * 2.0 * PI / nphi;
        ring += fn(std::cos(theta) * axis + std::sin(theta) * (std::cos(phi) * t + std::sin(phi) * b));
      }
      sum += ring * std::sin(theta) * dtheta * 2.0 * PI / nphi;
    }
  return sum;
}

// The directional albedo ∫ bsdf_eval(wo, wi) dwi (red channel) by quadrature
// over half vectors: wi = reflect(-wo, h), dwi = 4 (wo.h) dh (Walter et al.
// 2007), so the GGX peak at h = n is resolved for every wo.
double albedo_quadrature(BsdfInput m, vec3 wo, int ns = 500, int nphi = 256) {
  double alpha = gpu::bsdf_alpha(m.roughness);
  return integrate_cap(dvec3(0, 0, 1), alpha, PI / 2, ns, nphi, [&](dvec3 h) {
    double oh = glm::dot(dvec3(wo), h);
    if (oh <= 0.0) return 0.0;
    dvec3 wi = 2.0 * oh * h - dvec3(wo);
    return double(gpu::bsdf_eval(m, wo, vec3(wi)).x) * 4.0 * oh;
  });
}

struct Estimate {
  double mean;
  double std_error;
};

// The mean of bsdf_sample's weight (red) over n x n jittered strata.
Estimate albedo_sampled(BsdfInput m, vec3 wo, uint32_t n = 512) {
  double sum = 0.0, sum2 = 0.0;
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = 0; j < n; ++j) {
      uint32_t k = i * n + j;
      vec2 u((float(i) + random01(11, k)) / float(n), (float(j) + random01(12, k)) / float(n));
      u = glm::min(u, vec2(gpu::ONE_MINUS_EPSILON));
      double w = gpu::bsdf_sample(m, wo, u, random01(13, k)).weight.x;
      sum += w;
      sum2 += w * w;
    }
  double count = double(n) * n, mean = sum / count;
  return {mean, std::sqrt(std::max(sum2 / count - mean * mean, 0.0) / count)};
}

// 1. White furnace. A white conductor (base 1, metallic 1) reflects at most
// what it receives; single-scattering GGX loses the light that would bounce
// between microfacets more than once, so its albedo falls well below 1 at
// high roughness (exactly 1 - ln 2 = 0.3069 at roughness 1 and normal
// incidence, where D = 1/pi and V = 1 / (2 (1 + cos theta_i))). The white
// dielectric (base 1, metallic 0) conserves energy up to 40 degrees (1.0010
// at 45 degrees and roughness 0.3, 1.0004 at roughness 0.05);
// beyond, Appendix B's fresnel_mix weights the diffuse lobe by 1 - F(VdotH)
// with VdotH of each wi, not by 1 - F of the view angle, so it reflects
// more than it receives (Appendix B, "Coupling Diffuse and Specular
// Reflection", says so): 1.59 at 85 degrees and roughness 0.05. Those gains
// are pinned below as measured, the rest must be <= 1 + tolerance, the
// tolerance max(1e-3, 4 standard errors) for the sampled estimate and 1e-3
// for the quadrature (converged to ~5e-5: 500 x 256 against 2000 x 1024).
// Both estimates must agree within 1%: that checks bsdf_pdf (the sampler's
// density) against bsdf_eval.
TEST(Bsdf, WhiteFurnaceConservesEnergyAndSamplerAgreesWithQuadrature) {
  const float angles[] = {0.0f, 20.0f, 40.0f, 60.0f, 75.0f, 85.0f};
  struct Row {
    float metallic, roughness;
    double albedo[6];  // measured by the quadrature at the angles above
  };
  const Row rows[] = {
      {1.0f, 0.05f, {0.99996, 0.99996, 0.99996, 0.99995, 0.99991, 0.99953}},
      {1.0f, 0.3f, {0.99067, 0.98997, 0.98693, 0.97509, 0.93451, 0.88557}},
      {1.0f, 0.7f, {0.69775, 0.69484, 0.69022, 0.70397, 0.76470, 0.87369}},
      {1.0f, 1.0f, {0.30685, 0.31897, 0.36016, 0.45069, 0.59060, 0.78005}},
      {0.0f, 0.05f, {0.99993, 0.99977, 0.99953, 1.02525, 1.20258, 1.58633}},
      {0.0f, 0.3f, {0.99961, 0.99943, 0.99969, 1.02533, 1.14886, 1.29430}},
      {0.0f, 0.7f, {0.98788, 0.98776, 0.98807, 0.99344, 1.01025, 1.03770}},
      {0.0f, 1.0f, {0.97223, 0.97263, 0.97380, 0.97614, 0.98154, 0.99488}},
  };
  for (const Row& row : rows)
    for (int a = 0; a < 6; ++a) {
      BsdfInput m = material(vec3(1.0f), row.metallic, row.roughness);
      vec3 wo = view(angles[a]);
      double q = albedo_quadrature(m, wo);
      Estimate e = albedo_sampled(m, wo);
      SCOPED_TRACE(testing::Message() << "metallic " << row.metallic << " roughness " << row.roughness << " at "
                                      << angles[a] << " deg: quadrature " << q << ", sampled " << e.mean << " +- "
                                      << e.std_error);
      EXPECT_NEAR(e.mean, q, 0.01 * q) << "the sampler's pdf and the BRDF disagree";
      EXPECT_NEAR(q, row.albedo[a], 2e-3) << "the measured albedo changed";
      bool gains = row.metallic == 0.0f && angles[a] > 40.0f;  // Appendix B's fresnel_mix
      if (!gains) {
        EXPECT_LE(q, 1.0 + 1e-3);
        EXPECT_LE(e.mean, 1.0 + std::max(1e-3, 4.0 * e.std_error));
      }
    }
  // Analytic: white metal, roughness 1, normal incidence: 1 - ln 2.
  EXPECT_NEAR(albedo_quadrature(material(vec3(1.0f), 1.0f, 1.0f), vec3(0, 0, 1)), 1.0 - std::log(2.0), 1e-4);
}

// 2. bsdf_pdf integrates to 1 over the sphere of wi (the specular lobe may
// reflect below the surface, so below it the pdf is that lobe's density),
// by quadrature about the mirror direction.
TEST(Bsdf, PdfIntegratesToOneOverTheSphere) {
  const BsdfInput materials[] = {
      material(vec3(1.0f), 0.0f, 0.05f),  material(vec3(1.0f), 1.0f, 0.05f),
      material(vec3(0.9f, 0.5f, 0.1f), 0.5f, 0.3f), material(vec3(0.5f), 0.0f, 0.7f),
      material(vec3(0.7f), 1.0f, 1.0f),   material(vec3(0.0f), 0.0f, 0.5f),  // black: specular only
      material(vec3(1.0f), 0.0f, 0.0f),   // roughness 0: alpha clamped to BSDF_ALPHA_MIN
  };
  for (const BsdfInput& m : materials)
    for (float deg : {0.0f, 30.0f, 60.0f, 85.0f}) {
      vec3 wo = view(deg);
      dvec3 mirror(-wo.x, -wo.y, wo.z);
      double alpha = gpu::bsdf_alpha(m.roughness);
      double total = integrate_cap(mirror, 2.0 * alpha, PI, 600, 256,
                                   [&](dvec3 wi) { return double(gpu::bsdf_pdf(m, wo, vec3(wi))); });
      EXPECT_NEAR(total, 1.0, 2e-3) << "metallic " << m.metallic << " roughness " << m.roughness << " at " << deg;
    }
  EXPECT_EQ(gpu::bsdf_pdf(material(vec3(1.0f), 0.0f, 0.5f), vec3(0.0f, 0.6f, -0.8f), vec3(0, 0, 1)), 0.0f)
      << "no sample from below the surface";
}

// Wilson-Hilferty: the probability that a chi-square variable with k
// degrees of freedom exceeds x.
double chi2_survival(double x, double k) {
  double z = (std::cbrt(x / k) - (1.0 - 2.0 / (9.0 * k))) / std::sqrt(2.0 / (9.0 * k));
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

// 3. The sampled directions follow bsdf_pdf: 2^20 samples in 40 x 40 bins
// over the sphere (uniform in cos theta and phi); expected counts from the
// pdf (32 x 32 midpoints per bin); bins expecting fewer than 50 are pooled
// into one. The chi-square statistic's p-value must exceed 1e-4.
TEST(Bsdf, SampledDirectionsFollowThePdf) {
  struct Case {
    BsdfInput m;
    float deg;
  };
  const Case cases[] = {
      {material(vec3(1.0f), 1.0f, 0.3f), 45.0f},      {material(vec3(1.0f), 0.0f, 0.5f), 30.0f},
      {material(vec3(0.8f, 0.5f, 0.2f), 0.5f, 0.7f), 70.0f}, {material(vec3(0.6f), 0.0f, 1.0f), 0.0f},
      {material(vec3(0.9f), 1.0f, 0.2f), 80.0f},      {material(vec3(0.2f), 0.0f, 0.25f), 60.0f},
  };
  const int NT = 40, NP = 40, SUB = 32;
  const uint32_t N = 1u << 20;
  auto bin_of = [&](vec3 w) {
    int it = std::clamp(int((double(w.z) + 1.0) * 0.5 * NT), 0, NT - 1);
    double phi = std::atan2(double(w.y), double(w.x));
    if (phi < 0) phi += 2.0 * PI;
    int ip = std::clamp(int(phi / (2.0 * PI) * NP), 0, NP - 1);
    return it * NP + ip;
  };
  uint32_t seed = 100;
  for (const Case& c : cases) {
    vec3 wo = view(c.deg);
    std::vector<double> observed(NT * NP, 0.0), expected(NT * NP, 0.0);
    for (uint32_t k = 0; k < N; ++k) {
      vec2 u(random01(seed, 3 * k), random01(seed, 3 * k + 1));
      BsdfSample s = gpu::bsdf_sample(c.m, wo, u, random01(seed, 3 * k + 2));
      ASSERT_GT(s.pdf, 0.0f);
      ASSERT_NEAR(s.pdf, gpu::bsdf_pdf(c.m, wo, s.wi), 1e-5f * s.pdf) << "sample pdf is bsdf_pdf";
      observed[bin_of(s.wi)] += 1.0;
    }
    ++seed;
    double total = 0.0;
    for (int it = 0; it < NT; ++it)
      for (int ip = 0; ip < NP; ++ip) {
        double sum = 0.0;
        for (int a = 0; a < SUB; ++a)
          for (int b = 0; b < SUB; ++b) {
            double z = -1.0 + (it + (a + 0.5) / SUB) * 2.0 / NT;
            double phi = (ip + (b + 0.5) / SUB) * 2.0 * PI / NP;
            double r = std::sqrt(std::max(1.0 - z * z, 0.0));
            sum += gpu::bsdf_pdf(c.m, wo, vec3(dvec3(r * std::cos(phi), r * std::sin(phi), z)));
          }
        expected[it * NP + ip] = sum * (2.0 / NT) * (2.0 * PI / NP) / (SUB * SUB) * N;
        total += expected[it * NP + ip];
      }
    EXPECT_NEAR(total / N, 1.0, 3e-3) << "the bins' pdf quadrature";
    double chi2 = 0.0, pooled_obs = 0.0, pooled_exp = 0.0;
    int bins = 0;
    for (int i = 0; i < NT * NP; ++i) {
      if (expected[i] < 50.0) {
        pooled_obs += observed[i];
        pooled_exp += expected[i];
        continue;
      }
      chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
      ++bins;
    }
    if (pooled_exp >= 50.0) {
      chi2 += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp;
      ++bins;
    }
    double p = chi2_survival(chi2, bins - 1);
    EXPECT_GT(p, 1e-4) << "metallic " << c.m.metallic << " roughness " << c.m.roughness << " at " << c.deg
                       << ": chi2 " << chi2 << " over " << bins << " bins";
    EXPECT_GT(bins, 100);
  }
}

// A random direction in the upper hemisphere with z >= 0.01.
vec3 random_upper(uint32_t seed, uint32_t i) {
  float z = 0.01f + 0.99f * random01(seed, 2 * i);
  float phi = 2.0f * float(PI) * random01(seed, 2 * i + 1);
  float r = std::sqrt(std::max(1.0f - z * z, 0.0f));
  return vec3(r * std::cos(phi), r * std::sin(phi), z);
}

// 4. Helmholtz reciprocity: f(wo, wi) = f(wi, wo), with f = eval / cos.
TEST(Bsdf, Reciprocity) {
  const BsdfInput materials[] = {material(vec3(0.8f, 0.3f, 0.1f), 0.0f, 0.4f),
                                 material(vec3(0.9f, 0.6f, 0.3f), 1.0f, 0.2f),
                                 material(vec3(0.5f, 0.7f, 0.2f), 0.35f, 0.9f),
                                 material(vec3(1.0f), 0.0f, 0.05f)};
  for (const BsdfInput& m : materials)
    for (uint32_t i = 0; i < 2000; ++i) {
      vec3 wo = random_upper(21, i), wi = random_upper(22, i);
      vec3 f = gpu::bsdf_eval(m, wo, wi) / wi.z, g = gpu::bsdf_eval(m, wi, wo) / wo.z;
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(f[c], g[c], 1e-5f * std::max(f[c], g[c])) << i << " channel " << c;
    }
}

// 5. Values of Appendix B by hand.
TEST(Bsdf, MatchesAppendixBByHand) {
  // A Lambertian-looking dielectric: base (0.8, 0.4, 0.2), metallic 0,
  // roughness 1, so alpha = a2 = 1: D = 1/pi everywhere and
  // sqrt(a2 + (1 - a2) c^2) = 1, V = 1 / (2 (n.wo + n.wi)). f =
  // (1 - F) base / pi + F V D with F = 0.04 + 0.96 (1 - VdotH)^5.
  const dvec3 base(0.8, 0.4, 0.2);
  BsdfInput lambert = material(vec3(base), 0.0f, 1.0f);
  auto appendix_b = [&](double cos_o, double cos_i, double v_dot_h) {
    double F = 0.04 + 0.96 * std::pow(1.0 - v_dot_h, 5.0);
    double spec = (1.0 / PI) / (2.0 * (cos_o + cos_i));
    return ((1.0 - F) * base / PI + F * spec) * cos_i;
  };
  const double c45 = std::sqrt(0.5);
  struct Pair {
    vec3 wo, wi;
    double cos_o, cos_i, v_dot_h;
  } pairs[] = {
      // Normal incidence and reflection: h = n, VdotH = 1, F = 0.04, V = 1/4:
      // f cos = 0.96 base / pi + 0.04 / (4 pi) = (0.24765, 0.12541, 0.06430).
      {vec3(0, 0, 1), vec3(0, 0, 1), 1.0, 1.0, 1.0},
      // wi 60 degrees off: h 30 degrees off, VdotH = cos 30 = 0.8660254,
      // F = 0.04 + 0.96 * 0.1339746^5 = 0.0400414, V = 1/3; times cos 60.
      {vec3(0, 0, 1), view(60.0f), 1.0, 0.5, std::sqrt(3.0) / 2.0},
      // wo and wi 45 degrees off in perpendicular planes: wo + wi = (c, c, 2c),
      // VdotH = 1.5 / sqrt(3) = 0.8660254, V = 1 / (4 cos 45).
      {view(45.0f), vec3(0.0f, float(c45), float(c45)), c45, c45, std::sqrt(3.0) / 2.0},
  };
  for (const Pair& p : pairs) {
    dvec3 want = appendix_b(p.cos_o, p.cos_i, p.v_dot_h);
    vec3 got = gpu::bsdf_eval(lambert, p.wo, p.wi);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-5 * want[c]) << "channel " << c;
  }
  EXPECT_NEAR(gpu::bsdf_eval(lambert, vec3(0, 0, 1), vec3(0, 0, 1)).x, 0.247645, 1e-6);

  // Roughness 0.5 at normal incidence and reflection: alpha = 0.25,
  // D = 1 / (pi alpha^2) = 16 / pi, V = 1/4, V D = 4 / pi.
  const double vd = 4.0 / PI;
  // Schlick's f0 of the dielectric (ior 1.5) is 0.04: a black dielectric
  // has only its specular lobe.
  EXPECT_NEAR(gpu::bsdf_eval(material(vec3(0.0f), 0.0f, 0.5f), vec3(0, 0, 1), vec3(0, 0, 1)).x, 0.04 * vd, 1e-6);
  // A metal's f0 is its base colour.
  const vec3 gold(0.9f, 0.6f, 0.3f);
  vec3 metal = gpu::bsdf_eval(material(gold, 1.0f, 0.5f), vec3(0, 0, 1), vec3(0, 0, 1));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(metal[c], gold[c] * vd, 1e-5 * vd) << "channel " << c;
  // ... at every roughness: the ratio to a white metal is f0.
  for (float r : {0.05f, 0.3f, 1.0f}) {
    float white = gpu::bsdf_eval(material(vec3(1.0f), 1.0f, r), vec3(0, 0, 1), vec3(0, 0, 1)).x;
    EXPECT_NEAR(gpu::bsdf_eval(material(vec3(0.0f), 0.0f, r), vec3(0, 0, 1), vec3(0, 0, 1)).x / white, 0.04, 1e-6);
    EXPECT_NEAR(gpu::bsdf_eval(material(gold, 1.0f, r), vec3(0, 0, 1), vec3(0, 0, 1)).y / white, gold.y, 1e-6);
  }
  // Schlick's Fresnel away from normal incidence: wo 80 degrees off, wi its
  // mirror, so h = n and VdotH = cos 80 = 0.1736482, w = 0.8263518^5 =
  // 0.3853230. At roughness 1, D = 1/pi and V = 1 / (4 cos 80), so
  // f cos = F / (4 pi) for the metal, F = f0 + (1 - f0) w = (0.938532,
  // 0.754129, 0.569726) for the gold above; the dielectric adds its diffuse
  // lobe: (1 - F) base cos / pi + F / (4 pi), F = 0.04 + 0.96 w = 0.409910.
  {
    const double c = std::cos(80.0 * PI / 180.0), w = std::pow(1.0 - c, 5.0);
    vec3 wo80 = view(80.0f), mirror(-wo80.x, -wo80.y, wo80.z);
    vec3 m80 = gpu::bsdf_eval(material(gold, 1.0f, 1.0f), wo80, mirror);
    vec3 d80 = gpu::bsdf_eval(material(gold, 0.0f, 1.0f), wo80, mirror);
    double fd = 0.04 + 0.96 * w;
    for (int c3 = 0; c3 < 3; ++c3) {
      double f0 = gold[c3], fm = f0 + (1.0 - f0) * w;
      EXPECT_NEAR(m80[c3], fm / (4.0 * PI), 1e-5 * fm) << "metal, channel " << c3;
      double want = (1.0 - fd) * f0 * c / PI + fd / (4.0 * PI);
      EXPECT_NEAR(d80[c3], want, 1e-5 * want) << "dielectric, channel " << c3;
    }
    EXPECT_NEAR(m80.x, 0.938532 / (4.0 * PI), 1e-6);
  }
  // metallic mixes the two linearly.
  vec3 wo = view(20.0f), wi = vec3(-0.3f, 0.4f, std::sqrt(0.75f));
  vec3 half = gpu::bsdf_eval(material(gold, 0.5f, 0.4f), wo, wi);
  vec3 mixed = 0.5f * (gpu::bsdf_eval(material(gold, 0.0f, 0.4f), wo, wi) +
                       gpu::bsdf_eval(material(gold, 1.0f, 0.4f), wo, wi));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(half[c], mixed[c], 1e-6f);
}

// The shading frame is orthonormal and right-handed, round-trips, and is the
// basis of shading.h's cosine_direction.
TEST(Bsdf, ShadingFrameIsShadingsBasis) {
  for (uint32_t i = 0; i < 500; ++i) {
    vec3 n = random_upper(31, i);
    if (i % 2 == 1) n = -n;  // both hemispheres of Duff et al.'s sign switch
    gpu::ShadingFrame f = gpu::make_frame(n);
    EXPECT_NEAR(glm::dot(f.t, f.b), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(f.t, n), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(f.b, n), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(glm::cross(f.t, f.b) - n), 0.0f, 1e-5f) << "right-handed";
    vec3 v = glm::normalize(vec3(random01(32, i) - 0.5f, random01(33, i) - 0.5f, random01(34, i) - 0.5f));
    EXPECT_NEAR(glm::length(gpu::to_world(f, gpu::to_local(f, v)) - v), 0.0f, 1e-5f);
    EXPECT_NEAR(gpu::to_local(f, n).z, 1.0f, 1e-6f);
    vec2 u(random01(35, i), random01(36, i));
    vec3 mine = gpu::to_world(f, gpu::sample_cosine_local(u)), theirs = gpu::cosine_direction(n, u);
    EXPECT_NEAR(glm::length(mine - theirs), 0.0f, 1e-5f);
  }
}

// 6. No NaN or inf from any function at degenerate inputs: roughness 0 and
// 1, metallic 0 and 1, black and white, grazing and exactly tangent wo,
// wo from below, wi == wo, wi == -wo, wi the mirror direction, u at 0 and
// just below 1. bsdf_sample's weight is finite and >= 0 whenever its pdf > 0.
TEST(Bsdf, NoNanOrInfAtDegenerateInputs) {
  const float one = gpu::ONE_MINUS_EPSILON;
  const float grazing = 1e-7f;
  const float tiny = 1e-30f, denormal = 1e-40f;
  std::vector<vec3> dirs = {vec3(0, 0, 1), view(45.0f), view(89.0f),
                            vec3(std::sqrt(1.0f - grazing * grazing), 0.0f, grazing),
                            vec3(0.0f, 1.0f, tiny), vec3(1.0f, 0.0f, denormal), vec3(1, 0, 0),
                            vec3(0.6f, 0.0f, -0.8f), vec3(0, 0, -1), vec3(0.0f, -1.0f, grazing)};
  std::vector<float> us = {0.0f, 0.5f, one};
  int samples = 0;
  for (float roughness : {0.0f, 1e-4f, 0.05f, 0.5f, 1.0f})
    for (float metallic : {0.0f, 0.5f, 1.0f})
      for (float base : {0.0f, 0.5f, 1.0f}) {
        BsdfInput m = material(vec3(base), metallic, roughness);
        for (vec3 wo : dirs) {
          std::vector<vec3> wis = dirs;
          wis.push_back(-wo);
          wis.push_back(vec3(-wo.x, -wo.y, wo.z));  // mirror
          for (vec3 wi : wis) {
            vec3 f = gpu::bsdf_eval(m, wo, wi);
            float pdf = gpu::bsdf_pdf(m, wo, wi);
            ASSERT_TRUE(finite(f) && f.x >= 0 && f.y >= 0 && f.z >= 0)
                << "eval r " << roughness << " wo " << wo.x << "," << wo.z << " wi " << wi.x << "," << wi.z;
            ASSERT_TRUE(std::isfinite(pdf) && pdf >= 0.0f) << "pdf r " << roughness << " wo.z " << wo.z;
            float ps = gpu::bsdf_specular_probability(m, wo);
            ASSERT_TRUE(ps >= 0.0f && ps <= 1.0f);
          }
          for (float u0 : us)
            for (float u1 : us)
              for (float ul : us) {
                BsdfSample s = gpu::bsdf_sample(m, wo, vec2(u0, u1), ul);
                ASSERT_TRUE(finite(s.wi) && std::isfinite(s.pdf) && s.pdf >= 0.0f && finite(s.weight))
                    << "sample r " << roughness << " wo " << wo.x << "," << wo.z << " u " << u0 << "," << u1;
                ASSERT_TRUE(s.weight.x >= 0 && s.weight.y >= 0 && s.weight.z >= 0);
                if (s.pdf > 0.0f) {
                  ++samples;
                  EXPECT_NEAR(glm::length(s.wi), 1.0f, 1e-5f);
                } else {
                  EXPECT_EQ(s.weight, vec3(0.0f));
                }
                if (!(wo.z > 0.0f)) {
                  EXPECT_EQ(s.pdf, 0.0f) << "no sample from below";
                }
              }
        }
      }
  EXPECT_GT(samples, 1000);
  // The pieces at their limits.
  float a2_min = gpu::BSDF_ALPHA_MIN * gpu::BSDF_ALPHA_MIN;
  EXPECT_TRUE(std::isfinite(gpu::ggx_d(vec3(0, 0, 1), a2_min)));
  EXPECT_TRUE(std::isfinite(gpu::ggx_smith_v(vec3(1, 0, denormal), vec3(0, 1, denormal), a2_min)));
  EXPECT_EQ(gpu::bsdf_half_vector(vec3(0, 0, 1), vec3(0, 0, -1)), vec3(0.0f));
}

// 7. The power heuristic: symmetric (w(a, b) + w(b, a) = 1), in [0, 1],
// 1/2 for equal pdfs, and robust for 0, inf, huge and tiny pdfs.
TEST(Mis, PowerHeuristic) {
  using gpu::power_heuristic;
  EXPECT_FLOAT_EQ(power_heuristic(1.0f, 1.0f), 0.5f);
  EXPECT_FLOAT_EQ(power_heuristic(3.0f, 1.0f), 0.9f);
  EXPECT_FLOAT_EQ(power_heuristic(1.0f, 3.0f), 0.1f);
  EXPECT_EQ(power_heuristic(0.0f, 2.0f), 0.0f);
  EXPECT_EQ(power_heuristic(2.0f, 0.0f), 1.0f);
  EXPECT_EQ(power_heuristic(0.0f, 0.0f), 0.0f) << "no strategy can draw it: no weight";
  EXPECT_EQ(power_heuristic(INF, 5.0f), 1.0f);
  EXPECT_EQ(power_heuristic(5.0f, INF), 0.0f);
  EXPECT_EQ(power_heuristic(INF, INF), 0.5f);
  EXPECT_EQ(power_heuristic(INF, 0.0f), 1.0f);
  EXPECT_EQ(power_heuristic(std::nanf(""), 1.0f), 0.0f);
  EXPECT_EQ(power_heuristic(1.0f, std::nanf("")), 1.0f);
  EXPECT_NEAR(power_heuristic(1e30f, 2e30f), 0.2f, 1e-6f) << "squares overflow float";
  EXPECT_NEAR(power_heuristic(1e-30f, 2e-30f), 0.2f, 1e-6f) << "squares underflow";
  const float values[] = {0.0f, 1e-38f, 1e-20f, 1e-3f, 0.5f, 1.0f, 7.0f, 1e20f, 3e38f, INF};
  for (float a : values)
    for (float b : values) {
      float w = power_heuristic(a, b), v = power_heuristic(b, a);
      ASSERT_TRUE(w >= 0.0f && w <= 1.0f) << a << " " << b;
      if (a > 0.0f || b > 0.0f) {
        ASSERT_NEAR(w + v, 1.0f, 1e-6f) << a << " " << b;
      }
      if (a > b) {
        ASSERT_GE(w, 0.5f);
      }
    }
}

}  // namespace
}  // namespace vkrt
