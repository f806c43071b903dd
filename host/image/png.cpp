// PNG files (stb_image_write / stb_image) and the sRGB transfer function.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "check.hpp"
#include "image/image.hpp"
#include "shading.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
// stb_image's implementation is compiled in scene/gltf_loader.cpp (tinygltf).
#include <stb_image.h>

namespace vkrt {

// The same function the render pass decodes textures with.
float srgb_to_linear(float s) { return gpu::srgb_to_linear(s); }

float linear_to_srgb(float c) {
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

uint8_t linear_to_srgb8(float linear) {
  float c = std::isnan(linear) ? 0.0f : std::clamp(linear, 0.0f, 1.0f);
  return uint8_t(std::lround(linear_to_srgb(c) * 255.0f));
}

void write_png(const std::string& path, const Image& image) {
  CHECK(image.pixels.size() == size_t(image.width) * image.height);
  std::vector<uint8_t> bytes(image.pixels.size() * 4);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const glm::vec4& p = image.pixels[i];
    bytes[4 * i + 0] = linear_to_srgb8(p.x);
    bytes[4 * i + 1] = linear_to_srgb8(p.y);
    bytes[4 * i + 2] = linear_to_srgb8(p.z);
    float a = std::isnan(p.w) ? 0.0f : std::clamp(p.w, 0.0f, 1.0f);
    bytes[4 * i + 3] = uint8_t(std::lround(a * 255.0f));
  }
  if (!stbi_write_png(path.c_str(), int(image.width), int(image.height), 4, bytes.data(), int(image.width * 4)))
    throw Error(path + ": cannot write PNG");
}

Image read_png(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": no such file");
  int w = 0, h = 0, channels = 0;
  uint8_t* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw Error(path + ": cannot read PNG: " + stbi_failure_reason());
  // One table for the 256 codes: the same float arithmetic as per pixel.
  float table[256];
  for (int i = 0; i < 256; ++i) table[i] = srgb_to_linear(float(i) / 255.0f);
  Image image{uint32_t(w), uint32_t(h), std::vector<glm::vec4>(size_t(w) * h)};
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const uint8_t* p = data + 4 * i;
    image.pixels[i] = {table[p[0]], table[p[1]], table[p[2]], float(p[3]) / 255.0f};
  }
  stbi_image_free(data);
  return image;
}

}  // namespace vkrt
