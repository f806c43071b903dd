#include "render/tone_map.hpp"

#include <cmath>

#include "check.hpp"
#include "image/image.hpp"
#include "io/output_path.hpp"
#include "util/nearest_name.hpp"

namespace vkrt {

namespace {
std::string extension(const std::string& path) { return lowercase_extension(path); }
}  // namespace

ToneMap::Curve parse_tone_curve(const std::string& curve) {
  if (curve == "clamp") return ToneMap::Clamp;
  if (curve == "reinhard") return ToneMap::Reinhard;
  if (curve == "aces") return ToneMap::Aces;
  throw Error(unknown_name_message("tone curve", curve, {"clamp", "reinhard", "aces"}));
}

std::string tone_curve_name(ToneMap::Curve curve) {
  return curve == ToneMap::Clamp ? "clamp" : curve == ToneMap::Reinhard ? "reinhard" : "aces";
}

namespace {
uint32_t gpu_curve(ToneMap::Curve curve) {
  return curve == ToneMap::Clamp ? gpu::TONE_CLAMP : curve == ToneMap::Reinhard ? gpu::TONE_REINHARD : gpu::TONE_ACES;
}
}  // namespace

Image apply_tone_map(const Image& linear, const ToneMap& tone) {
  Image out = linear;
  float scale = std::exp2(tone.exposure);
  for (glm::vec4& p : out.pixels) {
    const glm::vec3 c = glm::vec3(p) * scale;
    const uint32_t curve = gpu_curve(tone.curve);
    p = glm::vec4(gpu::tone_curve(c.x, curve), gpu::tone_curve(c.y, curve), gpu::tone_curve(c.z, curve), p.w);
  }
  return out;
}

void check_image_path(const std::string& path) {
  std::string ext = extension(path);
  if (ext != ".png" && ext != ".exr" && ext != ".pfm")
    throw Error(path + ": unsupported image type '" + ext + "' (.png, .exr, .pfm)");
}

bool is_png_path(const std::string& path) {
  check_image_path(path);
  return extension(path) == ".png";
}

bool is_exr_path(const std::string& path) {
  check_image_path(path);
  return extension(path) == ".exr";
}

gpu::DisplayPush tone_map_push(const ToneMap& tone) {
  gpu::DisplayPush push{};
  push.mode = gpu::DISPLAY_TONE_MAPPED;
  push.curve = gpu_curve(tone.curve);
  push.exposure_scale = std::exp2(tone.exposure);
  push.range_max = 1.0f;
  return push;
}

std::vector<uint32_t> tone_map_rgba8(const Image& linear, const ToneMap& tone) {
  Image mapped = apply_tone_map(linear, tone);
  std::vector<uint32_t> out(mapped.pixels.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const glm::vec4& p = mapped.pixels[i];
    out[i] = uint32_t(linear_to_srgb8(p.x)) | uint32_t(linear_to_srgb8(p.y)) << 8 |
             uint32_t(linear_to_srgb8(p.z)) << 16 | 255u << 24;
  }
  return out;
}

}  // namespace vkrt
