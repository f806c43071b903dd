// Environment maps (`--env FILE.exr|.hdr`): an equirectangular image of the
// radiance arriving from every direction, with the tables that sample it in
// proportion to luminance per solid angle. shaders/shared/environment.h holds
// the mapping (direction <-> uv: theta = atan2(|dir.xz|, dir.y), phi =
// atan2(dir.x, -dir.z), u = 0.5 + phi / (2 pi), v = theta / pi; -Z at the
// image centre, +Y the top row), the sampling and the pdf; the methods here
// call the same functions the shaders do, so CPU and GPU agree.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "environment.h"
#include "image/image.hpp"

namespace vkrt {

// The largest map: 2^23 texels (4096 x 2048; 128 MiB of vec4 texels, the
// smallest maxStorageBufferRange vkrt runs on, lavapipe's), at most 65536
// texels along either side.
inline constexpr uint64_t MAX_ENVIRONMENT_TEXELS = uint64_t(1) << 23;
inline constexpr uint32_t MAX_ENVIRONMENT_SIDE = 65536;

struct EnvSample {
  glm::vec3 dir{0.0f};       // unit
  float pdf = 0.0f;          // per solid angle
  glm::vec3 radiance{0.0f};  // of the texel drawn
  uint32_t texel = 0;        // j * width + i
};

// What the GPU needs, in flat vectors (shaders/shared/environment.h gives
// the layouts), and the same sampling on the CPU. Luminance is Rec. 709's,
// 0.2126 R + 0.7152 G + 0.0722 B.
struct EnvironmentMap {
  gpu::GpuEnvironment info{};           // width, height, power
  std::vector<glm::vec4> texels;        // RGB radiance, alpha 1 (unused); row-major, top row first
  std::vector<float> marginal_cdf;      // height + 1
  std::vector<float> conditional_cdf;   // height * (width + 1)

  uint32_t width() const { return info.width; }
  uint32_t height() const { return info.height; }
  // A direction drawn in proportion to luminance per solid angle, u in [0,1)^2.
  EnvSample sample(glm::vec2 u) const;
  // The solid-angle density sample() draws dir with.
  float pdf(glm::vec3 dir) const;
  // The radiance arriving from dir (nearest texel; dir need not be unit).
  glm::vec3 radiance(glm::vec3 dir) const;
  gpu::EnvTables tables() const { return {marginal_cdf.data(), conditional_cdf.data()}; }
};

// Builds the tables of an equirectangular image. `source` names it in
// errors (the file): an empty image, one beyond the size limits above, or a
// texel whose R, G or B is NaN, infinite or negative (the first one, by x
// and y, is named) is an Error. Alpha is ignored.
EnvironmentMap make_environment(const Image& image, const std::string& source = "environment map");
// read_image (.exr, .hdr, .pfm, .png) then make_environment, errors naming the file.
EnvironmentMap load_environment(const std::string& path);

// The degenerate maps: a constant sky (1 x 1) and a two-colour gradient
// from the zenith (top row) to the nadir (bottom row), linear in the polar
// angle at the row centres (1 x rows).
Image constant_sky(glm::vec3 radiance);
Image gradient_sky(glm::vec3 zenith, glm::vec3 nadir, uint32_t rows = 32);

}  // namespace vkrt
