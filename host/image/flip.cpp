// LDR-FLIP (Andersson et al. 2020, see flip.hpp). The pipeline, per pixel:
//   1. linear RGB, clamped to [0, 1] -> CIE XYZ (D65) -> YCxCz opponent space;
//   2. colour: spatial filtering with the contrast sensitivity functions of
//      the achromatic, red-green and blue-yellow channels (sums of Gaussians
//      in the spatial domain, separable), back to linear RGB, clamped, then
//      CIELAB with the Hunt adjustment, HyAB distance, raised to qc and
//      remapped to [0, 1] by cmax (the distance of green to blue);
//   3. features: edges (1st derivative of a Gaussian) and points (2nd
//      derivative) of the normalised luminance, difference of magnitudes;
//   4. FLIP = colour ^ (1 - feature); the mean over all pixels.
// Borders are clamped to the edge, as in the reference implementation. All
// arithmetic is float, in the reference's order, so that it agrees closely.
#include <algorithm>
#include <cmath>

#include "check.hpp"
#include "image/flip.hpp"

namespace vkrt {
namespace {

constexpr float kPi = 3.14159265358979f;

// ---- constants (the paper, Sections 4 and 5; NVlabs/flip) ------------------
constexpr float kQc = 0.7f;    // exponent of the colour difference
constexpr float kPc = 0.4f;    // colour-difference breakpoint, as a fraction of cmax
constexpr float kPt = 0.95f;   // ... mapped to this error
constexpr float kW = 0.082f;   // feature filter width in degrees
constexpr float kQf = 0.5f;    // exponent of the feature difference
// Spatial contrast sensitivity: a * sqrt(pi / b) * exp(-pi^2 x^2 / b), x in
// degrees; achromatic (Y), red-green (Cx) one Gaussian, blue-yellow (Cz) two.
constexpr glm::vec3 kA1{1.0f, 1.0f, 34.1f};
constexpr glm::vec3 kB1{0.0047f, 0.0053f, 0.04f};
constexpr glm::vec3 kA2{0.0f, 0.0f, 13.5f};
constexpr glm::vec3 kB2{1.0e-5f, 1.0e-5f, 0.025f};
// D65 reference white and its inverse.
constexpr glm::vec3 kWhite{0.950428545f, 1.000000000f, 1.088900371f};
constexpr glm::vec3 kInvWhite{1.052156925f, 1.000000000f, 0.918357670f};

// ---- colour spaces ----------------------------------------------------------
glm::vec3 linear_rgb_to_xyz(glm::vec3 c) {
  return {(10135552.0f / 24577794.0f) * c.x + (8788810.0f / 24577794.0f) * c.y + (4435075.0f / 24577794.0f) * c.z,
          (2613072.0f / 12288897.0f) * c.x + (8788810.0f / 12288897.0f) * c.y + (887015.0f / 12288897.0f) * c.z,
          (1425312.0f / 73733382.0f) * c.x + (8788810.0f / 73733382.0f) * c.y + (70074185.0f / 73733382.0f) * c.z};
}

glm::vec3 xyz_to_linear_rgb(glm::vec3 c) {
  return {3.241003275f * c.x + -1.537398934f * c.y + -0.498615861f * c.z,
          -0.969224334f * c.x + 1.875930071f * c.y + 0.041554224f * c.z,
          0.055639423f * c.x + -0.204011202f * c.y + 1.057148933f * c.z};
}

glm::vec3 xyz_to_ycxcz(glm::vec3 xyz) {
  glm::vec3 n = xyz * kInvWhite;
  return {116.0f * n.y - 16.0f, 500.0f * (n.x - n.y), 200.0f * (n.y - n.z)};
}

glm::vec3 ycxcz_to_xyz(glm::vec3 c) {
  float y = (c.x + 16.0f) / 116.0f;
  return glm::vec3(y + c.y / 500.0f, y, y - c.z / 200.0f) * kWhite;
}

glm::vec3 xyz_to_lab(glm::vec3 xyz) {
  constexpr float delta = 6.0f / 29.0f;
  constexpr float delta_cube = delta * delta * delta;
  constexpr float factor = 1.0f / (3.0f * delta * delta);
  constexpr float term = 4.0f / 29.0f;
  glm::vec3 n = xyz * kInvWhite;
  auto f = [&](float t) { return t > delta_cube ? std::pow(t, 1.0f / 3.0f) : factor * t + term; };
  glm::vec3 fn{f(n.x), f(n.y), f(n.z)};
  return {116.0f * fn.y - 16.0f, 500.0f * (fn.x - fn.y), 200.0f * (fn.y - fn.z)};
}

// Hunt effect: chroma scaled by lightness, (L, 0.01 L a, 0.01 L b).
glm::vec3 hunt(glm::vec3 lab) { return {lab.x, 0.01f * lab.x * lab.y, 0.01f * lab.x * lab.z}; }

// HyAB: city-block in L, Euclidean in (a, b).
float hyab(glm::vec3 p, glm::vec3 q) {
  return std::fabs(p.x - q.x) + std::sqrt((p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
}

// Clamp to [0, 1] with NaN -> 0, as the reference's max-then-min does.
float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }
glm::vec3 clamp01(glm::vec3 v) { return {clamp01(v.x), clamp01(v.y), clamp01(v.z)}; }

// ---- separable filtering with clamp-to-edge borders --------------------------
struct Plane {
  int w, h;
};

// out[p] = sum over k in [-r, r] of accumulate(weight index k + r, in[p + k
// along one axis]), the source index clamped to the image.
template <class Out, class In, class Accumulate>
std::vector<Out> filter_pass(const std::vector<In>& in, Plane plane, int radius, bool along_x, Accumulate accumulate) {
  std::vector<Out> out(size_t(plane.w) * plane.h);
  for (int y = 0; y < plane.h; ++y)
    for (int x = 0; x < plane.w; ++x) {
      Out sum{};
      for (int k = -radius; k <= radius; ++k) {
        int xx = along_x ? std::clamp(x + k, 0, plane.w - 1) : x;
        int yy = along_x ? y : std::clamp(y + k, 0, plane.h - 1);
        accumulate(sum, k + radius, in[size_t(yy) * plane.w + xx]);
      }
      out[size_t(y) * plane.w + x] = sum;
    }
  return out;
}

// ---- colour pipeline ----------------------------------------------------------
float gaussian(float x2, float a, float b) { return a * std::sqrt(kPi / b) * std::exp(-kPi * kPi * x2 / b); }
// The square root of the 2D weight's amplitude, so that a Cz Gaussian is
// separable: g(x) g(y) with g = sqrt(a sqrt(pi / b)) exp(-pi^2 x^2 / b).
float gaussian_sqrt(float x2, float a, float b) {
  return std::sqrt(a * std::sqrt(kPi / b)) * std::exp(-kPi * kPi * x2 / b);
}

int spatial_radius(float ppd) {
  float b_max = std::max({kB1.x, kB1.y, kB1.z, kB2.x, kB2.y, kB2.z});
  return int(std::ceil(3.0f * std::sqrt(b_max / (2.0f * kPi * kPi)) * ppd));
}

// 1D weights per tap: (Y, Cx, Cz first Gaussian, Cz second Gaussian). Y and
// Cx each sum to 1; the two Cz parts are scaled so that the 2D sum of
// g1(x) g1(y) + g2(x) g2(y) is 1.
std::vector<glm::vec4> spatial_kernel(float ppd, int radius) {
  std::vector<glm::vec4> k(2 * radius + 1);
  glm::vec4 sum{0.0f};
  for (int i = 0; i < int(k.size()); ++i) {
    float x = float(i - radius) / ppd;
    float x2 = x * x;
    k[i] = {gaussian(x2, kA1.x, kB1.x), gaussian(x2, kA1.y, kB1.y), gaussian_sqrt(x2, kA1.z, kB1.z),
            gaussian_sqrt(x2, kA2.z, kB2.z)};
    sum += k[i];
  }
  float cz_norm = 1.0f / std::sqrt(sum.z * sum.z + sum.w * sum.w);
  for (glm::vec4& w : k) w *= glm::vec4(1.0f / sum.x, 1.0f / sum.y, cz_norm, cz_norm);
  return k;
}

// Spatially filtered YCxCz -> linear RGB (clamped) -> Hunt-adjusted CIELAB.
std::vector<glm::vec3> filtered_hunt_lab(const std::vector<glm::vec3>& ycxcz, Plane plane,
                                         const std::vector<glm::vec4>& kernel) {
  int r = int(kernel.size()) / 2;
  std::vector<glm::vec4> in(ycxcz.size());
  for (size_t i = 0; i < in.size(); ++i) in[i] = {ycxcz[i].x, ycxcz[i].y, ycxcz[i].z, ycxcz[i].z};
  auto accumulate = [&](glm::vec4& sum, int k, const glm::vec4& v) { sum += kernel[k] * v; };
  std::vector<glm::vec4> rows = filter_pass<glm::vec4>(in, plane, r, true, accumulate);
  std::vector<glm::vec4> both = filter_pass<glm::vec4>(rows, plane, r, false, accumulate);
  std::vector<glm::vec3> out(both.size());
  for (size_t i = 0; i < out.size(); ++i) {
    glm::vec3 filtered{both[i].x, both[i].y, both[i].z + both[i].w};
    glm::vec3 rgb = clamp01(xyz_to_linear_rgb(ycxcz_to_xyz(filtered)));
    out[i] = hunt(xyz_to_lab(linear_rgb_to_xyz(rgb)));
  }
  return out;
}

// The colour difference in [0, 1]: HyAB^qc, [0, pc cmax] mapped linearly to
// [0, pt] and [pc cmax, cmax] to [pt, 1].
float colour_error(glm::vec3 ref_lab, glm::vec3 test_lab) {
  static const float cmax = std::pow(hyab(hunt(xyz_to_lab(linear_rgb_to_xyz({0.0f, 1.0f, 0.0f}))),
                                          hunt(xyz_to_lab(linear_rgb_to_xyz({0.0f, 0.0f, 1.0f})))),
                                     kQc);
  const float pccmax = kPc * cmax;
  float d = std::pow(hyab(ref_lab, test_lab), kQc);
  return d < pccmax ? d * (kPt / pccmax) : kPt + ((d - pccmax) / (cmax - pccmax)) * (1.0f - kPt);
}

// ---- feature pipeline -----------------------------------------------------------
// Per tap: (Gaussian, 1st derivative, 2nd derivative), sigma = w ppd / 2
// pixels. The Gaussian sums to 1; the positive and negative weights of each
// derivative sum to 1 and -1.
std::vector<glm::vec3> feature_kernel(float ppd) {
  const float sigma = 0.5f * kW * ppd;
  const int radius = int(std::ceil(3.0f * sigma));
  std::vector<glm::vec3> k(2 * radius + 1);
  float g_sum = 0, dg_pos = 0, dg_neg = 0, ddg_pos = 0, ddg_neg = 0;
  for (int i = 0; i < int(k.size()); ++i) {
    float x = float(i - radius);
    float g = std::exp(-(x * x) / (2.0f * sigma * sigma));
    float dg = -x * g;
    float ddg = (x * x / (sigma * sigma) - 1.0f) * g;
    g_sum += g;
    (dg > 0.0f ? dg_pos : dg_neg) += std::fabs(dg);
    (ddg > 0.0f ? ddg_pos : ddg_neg) += std::fabs(ddg);
    k[i] = {g, dg, ddg};
  }
  for (glm::vec3& w : k) w = {w.x / g_sum, w.y / (w.y > 0.0f ? dg_pos : dg_neg), w.z / (w.z > 0.0f ? ddg_pos : ddg_neg)};
  return k;
}

// (edge magnitude, point magnitude) of the luminance (Y + 16) / 116.
std::vector<glm::vec2> features(const std::vector<glm::vec3>& ycxcz, Plane plane, const std::vector<glm::vec3>& kernel) {
  int r = int(kernel.size()) / 2;
  std::vector<float> grey(ycxcz.size());
  for (size_t i = 0; i < grey.size(); ++i) grey[i] = ycxcz[i].x * (1.0f / 116.0f) + 16.0f / 116.0f;
  // Along x: (d/dx, d2/dx2, Gaussian) of the luminance.
  std::vector<glm::vec3> rows = filter_pass<glm::vec3>(
      grey, plane, r, true, [&](glm::vec3& s, int k, float v) { s += glm::vec3(kernel[k].y, kernel[k].z, kernel[k].x) * v; });
  // Along y: Gaussian of the x derivatives, derivatives of the x Gaussian.
  std::vector<glm::vec4> both = filter_pass<glm::vec4>(rows, plane, r, false, [&](glm::vec4& s, int k, const glm::vec3& v) {
    s += glm::vec4(kernel[k].x * v.x, kernel[k].x * v.y, kernel[k].y * v.z, kernel[k].z * v.z);
  });
  std::vector<glm::vec2> out(both.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const glm::vec4& d = both[i];  // dx, ddx, dy, ddy
    out[i] = {std::sqrt(d.x * d.x + d.z * d.z), std::sqrt(d.y * d.y + d.w * d.w)};
  }
  return out;
}

}  // namespace

std::vector<float> flip_error_map(const Image& reference, const Image& test, const FlipOptions& options) {
  if (reference.width != test.width || reference.height != test.height)
    throw Error("FLIP: image sizes differ: " + std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                " and " + std::to_string(test.width) + "x" + std::to_string(test.height));
  if (reference.pixels.empty()) throw Error("FLIP: empty images");
  CHECK(reference.pixels.size() == size_t(reference.width) * reference.height);
  CHECK(test.pixels.size() == reference.pixels.size());
  const Plane plane{int(reference.width), int(reference.height)};

  // 1. Clamped linear RGB -> YCxCz.
  auto to_ycxcz = [](const Image& image) {
    std::vector<glm::vec3> out(image.pixels.size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = xyz_to_ycxcz(linear_rgb_to_xyz(clamp01(glm::vec3(image.pixels[i]))));
    return out;
  };
  std::vector<glm::vec3> ref = to_ycxcz(reference), tst = to_ycxcz(test);

  // 2. Colour.
  std::vector<glm::vec4> spatial = spatial_kernel(options.ppd, spatial_radius(options.ppd));
  std::vector<glm::vec3> ref_lab = filtered_hunt_lab(ref, plane, spatial);
  std::vector<glm::vec3> test_lab = filtered_hunt_lab(tst, plane, spatial);

  // 3. Features.
  std::vector<glm::vec3> feature = feature_kernel(options.ppd);
  std::vector<glm::vec2> ref_features = features(ref, plane, feature);
  std::vector<glm::vec2> test_features = features(tst, plane, feature);

  // 4. Combination.
  std::vector<float> error(ref.size());
  for (size_t i = 0; i < error.size(); ++i) {
    glm::vec2 diff = glm::abs(ref_features[i] - test_features[i]);
    float feature_error = std::pow(std::max(diff.x, diff.y) / std::sqrt(2.0f), kQf);
    error[i] = std::pow(colour_error(ref_lab[i], test_lab[i]), 1.0f - feature_error);
  }
  return error;
}

double mean_flip(const Image& reference, const Image& test) {
  std::vector<float> map = flip_error_map(reference, test);
  double sum = 0;
  for (float e : map) sum += e;
  return sum / double(map.size());
}

}  // namespace vkrt
