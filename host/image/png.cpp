#include <algorithm>
#include <cmath>

#include "check.hpp"
#include "image/image.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace vkrt {

uint8_t linear_to_srgb8(float linear) {
  float c = std::isnan(linear) ? 0.0f : std::clamp(linear, 0.0f, 1.0f);
  float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return uint8_t(std::lround(s * 255.0f));
}

void write_png(const std::string& path, const Image& image) {
  CHECK(image.pixels.size() == size_t(image.width) * image.height);
  std::vector<uint8_t> bytes(image.pixels.size() * 4);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const glm::vec4& p = image.pixels[i];
    bytes[4 * i + 0] = linear_to_srgb8(p.x);
    bytes[4 * i + 1] = linear_to_srgb8(p.y);
    bytes[4 * i + 2] = linear_to_srgb8(p.z);
    bytes[4 * i + 3] = uint8_t(std::lround(std::clamp(p.w, 0.0f, 1.0f) * 255.0f));
  }
  if (!stbi_write_png(path.c_str(), int(image.width), int(image.height), 4, bytes.data(), int(image.width * 4)))
    throw Error(path + ": cannot write PNG");
}

}  // namespace vkrt
