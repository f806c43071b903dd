// PNG files (stb_image_write / stb_image) and the sRGB transfer function.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "check.hpp"
#include "image/image.hpp"
#include "image/rgba8_decode.hpp"
#include "image/stb_guard.hpp"
#include "io/output_path.hpp"
#include "shading.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace vkrt {

// The same function the render pass decodes textures with.
float srgb_to_linear(float s) { return gpu::srgb_to_linear(s); }

float linear_to_srgb(float c) {
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

namespace {

// The transfer function in double: the reference the thresholds round from.
double linear_to_srgb_exact(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }
double srgb_to_linear_exact(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }

std::array<float, 255> make_srgb8_thresholds() {
  std::array<float, 255> t{};
  for (int k = 0; k < 255; ++k) {
    double target = (k + 0.5) / 255.0;  // the encoded value where code k rounds up to k + 1
    auto rounds_up = [&](float x) { return linear_to_srgb_exact(double(x)) >= target; };
    float x = float(srgb_to_linear_exact(target));
    // The inverse is close; step to the smallest float that rounds up.
    while (!rounds_up(x)) x = std::nextafter(x, 2.0f);
    while (x > 0.0f && rounds_up(std::nextafter(x, -1.0f))) x = std::nextafter(x, -1.0f);
    t[size_t(k)] = x;
  }
  return t;
}

// Encodes in memory, then writes with every write checked (write_file:
// atomically, the temporary removed on failure): stbi_write_png ignores
// what fwrite returns, so a full disk would leave a short PNG reported as written.
void save_png(const std::string& path, uint32_t width, uint32_t height, const uint8_t* rgba) {
  std::string file;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
  };
  if (!stbi_write_png_to_func(append, &file, int(width), int(height), 4, rgba, int(width * 4)))
    throw Error(path + ": cannot write PNG: encoding failed");
  write_file(path, file.data(), file.size());
}

}  // namespace

const std::array<float, 255>& srgb8_thresholds() {
  static const std::array<float, 255> thresholds = make_srgb8_thresholds();
  return thresholds;
}

uint8_t linear_to_srgb8(float linear) {
  if (std::isnan(linear)) return 0;
  const auto& t = srgb8_thresholds();
  return uint8_t(std::upper_bound(t.begin(), t.end(), linear) - t.begin());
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
  save_png(path, image.width, image.height, bytes.data());
}

void write_png_rgba8(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint32_t>& rgba8) {
  CHECK(rgba8.size() == size_t(width) * height);
  std::vector<uint8_t> bytes(rgba8.size() * 4);
  for (size_t i = 0; i < rgba8.size(); ++i)
    for (int c = 0; c < 4; ++c) bytes[4 * i + size_t(c)] = uint8_t(rgba8[i] >> (8 * c));
  save_png(path, width, height, bytes.data());
}

Image read_png(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": no such file");
  const std::vector<uint8_t> file = stb_file_bytes(path);
  uint32_t w = 0, h = 0;
  std::vector<uint8_t> rgba8;
  if (std::string problem = decode_rgba8(file.data(), file.size(), "cannot read PNG: ", w, h, rgba8); !problem.empty())
    throw Error(path + ": " + problem);
  // One table for the 256 codes: the same float arithmetic as per pixel.
  float table[256];
  for (int i = 0; i < 256; ++i) table[i] = srgb_to_linear(float(i) / 255.0f);
  Image image{w, h, std::vector<glm::vec4>(size_t(w) * h)};
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const uint8_t* p = rgba8.data() + 4 * i;
    image.pixels[i] = {table[p[0]], table[p[1]], table[p[2]], float(p[3]) / 255.0f};
  }
  return image;
}

}  // namespace vkrt
