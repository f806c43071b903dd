// Environment maps: the checks on the image, the sampling tables (summed in
// double, stored as float), and the CPU side of shaders/shared/environment.h.
#include "render/environment.hpp"

#include <cmath>
#include <sstream>

#include "check.hpp"

namespace vkrt {
namespace {

double texel_luminance(const glm::vec4& t) { return 0.2126 * t.x + 0.7152 * t.y + 0.0722 * t.z; }

void check_image(const Image& image, const std::string& source) {
  if (image.width == 0 || image.height == 0) throw Error(source + ": the environment map is empty (0 texels)");
  if (image.width > MAX_ENVIRONMENT_SIDE || image.height > MAX_ENVIRONMENT_SIDE ||
      uint64_t(image.width) * image.height > MAX_ENVIRONMENT_TEXELS)
    throw Error(source + ": a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                " environment map is too large (at most 2^23 texels, e.g. 4096x2048, and 65536 along a side)");
  CHECK(image.pixels.size() == size_t(image.width) * image.height);
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x) {
      const glm::vec4& p = image.at(x, y);
      bool good = true;
      for (int c = 0; c < 3; ++c) good = good && std::isfinite(p[c]) && p[c] >= 0.0f;
      if (good) continue;
      std::ostringstream msg;
      msg << source << ": texel (" << x << ", " << y << ") of the " << image.width << "x" << image.height
          << " environment map is (" << p.x << ", " << p.y << ", " << p.z
          << "): radiance must be finite and non-negative in R, G and B";
      throw Error(msg.str());
    }
}

// values[0 .. n] := the running sums of weights[0 .. n) over their total,
// from exactly 0 to exactly 1 (the total must be positive).
void write_cdf(const std::vector<double>& weights, double total, float* values) {
  double sum = 0.0;
  values[0] = 0.0f;
  for (size_t k = 0; k < weights.size(); ++k) {
    sum += weights[k];
    values[k + 1] = float(sum / total);
  }
  values[weights.size()] = 1.0f;
}

}  // namespace

EnvironmentMap make_environment(const Image& image, const std::string& source) {
  check_image(image, source);
  const uint32_t w = image.width, h = image.height;
  EnvironmentMap env;
  env.info = {w, h, 0.0f, 0u};
  env.texels.resize(image.pixels.size());
  for (size_t k = 0; k < image.pixels.size(); ++k) env.texels[k] = glm::vec4(glm::vec3(image.pixels[k]), 1.0f);

  // --- Weights: luminance times the texel's solid angle ----------------------
  // Omega_j = (2 pi / W)(cos theta_j - cos theta_(j+1)) = (4 pi / W) sin((j + 1/2) pi / H) sin(pi / (2 H)).
  const double pi = 3.14159265358979323846;
  std::vector<double> omega(h), row_weight(h);
  for (uint32_t j = 0; j < h; ++j) omega[j] = 4.0 * pi / w * std::sin((j + 0.5) * pi / h) * std::sin(0.5 * pi / h);
  double power = 0.0;
  for (uint32_t j = 0; j < h; ++j) {
    double row = 0.0;
    for (uint32_t i = 0; i < w; ++i) row += texel_luminance(env.texels[size_t(j) * w + i]);
    row_weight[j] = row * omega[j];
    power += row_weight[j];
  }
  env.info.power = float(power);
  // A black map: sample by solid angle alone (every texel's luminance taken as 1).
  const bool black = !(power > 0.0);

  // --- The conditional CDF of each row, then the marginal CDF over rows --------
  env.conditional_cdf.resize(size_t(h) * (w + 1));
  std::vector<double> weights(w);
  for (uint32_t j = 0; j < h; ++j) {
    double row = 0.0;
    for (uint32_t i = 0; i < w; ++i) {
      weights[i] = black ? 1.0 : texel_luminance(env.texels[size_t(j) * w + i]);
      row += weights[i];
    }
    // A black row of a bright map is never drawn (its marginal interval is
    // empty); its CDF is uniform so that it is still a CDF.
    if (!(row > 0.0)) {
      weights.assign(w, 1.0);
      row = w;
    }
    write_cdf(weights, row, &env.conditional_cdf[size_t(j) * (w + 1)]);
  }
  env.marginal_cdf.resize(size_t(h) + 1);
  double total = 0.0;
  for (uint32_t j = 0; j < h; ++j) {
    if (black) row_weight[j] = omega[j];
    total += row_weight[j];
  }
  write_cdf(row_weight, total, env.marginal_cdf.data());
  return env;
}

EnvironmentMap load_environment(const std::string& path) { return make_environment(read_image(path), path); }

EnvSample EnvironmentMap::sample(glm::vec2 u) const {
  gpu::EnvSample s = gpu::env_sample(tables(), info, u);
  return {s.dir, s.pdf, glm::vec3(texels[s.texel]), s.texel};
}

float EnvironmentMap::pdf(glm::vec3 dir) const { return gpu::env_pdf(tables(), info, dir); }

glm::vec3 EnvironmentMap::radiance(glm::vec3 dir) const {
  return glm::vec3(texels[gpu::env_texel_index(info, dir)]);
}

Image constant_sky(glm::vec3 radiance) { return Image{1, 1, {glm::vec4(radiance, 1.0f)}}; }

Image gradient_sky(glm::vec3 zenith, glm::vec3 nadir, uint32_t rows) {
  CHECK(rows >= 1);
  Image image{1, rows, std::vector<glm::vec4>(rows)};
  for (uint32_t j = 0; j < rows; ++j)
    image.pixels[j] = glm::vec4(glm::mix(zenith, nadir, (float(j) + 0.5f) / float(rows)), 1.0f);
  return image;
}

}  // namespace vkrt
