#include "render/tone_map.hpp"

#include <cmath>

#include "check.hpp"
#include "image/image.hpp"

namespace vkrt {

namespace {
std::string extension(const std::string& path) {
  size_t dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(dot);
}
}  // namespace

ToneMap::Curve parse_tone_curve(const std::string& curve) {
  if (curve == "clamp") return ToneMap::Clamp;
  if (curve == "reinhard") return ToneMap::Reinhard;
  throw Error("unknown tone curve '" + curve + "' (clamp, reinhard)");
}

Image apply_tone_map(const Image& linear, const ToneMap& tone) {
  Image out = linear;
  float scale = std::exp2(tone.exposure);
  for (glm::vec4& p : out.pixels) {
    glm::vec3 c = glm::vec3(p) * scale;
    if (tone.curve == ToneMap::Reinhard) c = c / (1.0f + c);
    p = glm::vec4(c, p.w);
  }
  return out;
}

void check_image_path(const std::string& path) {
  std::string ext = extension(path);
  if (ext != ".png" && ext != ".exr" && ext != ".pfm")
    throw Error(path + ": unsupported image type '" + ext + "' (.png, .exr, .pfm)");
}

void write_render_image(const std::string& path, const Image& linear, const ToneMap& tone) {
  check_image_path(path);
  if (extension(path) == ".png") write_image(path, apply_tone_map(linear, tone));
  else write_image(path, linear);
}

}  // namespace vkrt
