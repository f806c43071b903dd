// Linear float RGBA images and their files: PNG (8-bit, sRGB-encoded), PFM
// and OpenEXR (32-bit float, linear). docs/formats.md gives the layouts.
// Every reader and writer throws vkrt::Error naming the file and the problem.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace vkrt {

struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::vec4> pixels;  // linear RGBA, row-major, top row first

  const glm::vec4& at(uint32_t x, uint32_t y) const { return pixels[size_t(y) * width + x]; }
};

// The sRGB transfer function (IEC 61966-2-1), in float.
float srgb_to_linear(float encoded);
float linear_to_srgb(float linear);
uint8_t linear_to_srgb8(float linear);  // clamped to [0, 1], NaN -> 0

// PNG: RGBA 8-bit, colour clamped and sRGB-encoded, alpha clamped and linear.
void write_png(const std::string& path, const Image& image);
// Any PNG stb_image reads (grey, grey+alpha, RGB, RGBA; 16-bit is reduced to
// 8 bits); colour decoded from sRGB to linear, alpha 1 where absent.
Image read_png(const std::string& path);

// PFM ("PF", RGB float32, little-endian, rows bottom to top); alpha dropped.
void write_pfm(const std::string& path, const Image& image);
// Reads "PF" (RGB) and "Pf" (grey) in either byte order; alpha 1.
Image read_pfm(const std::string& path);

// OpenEXR via tinyexr: R, G, B, A channels, 32-bit float, ZIP compressed.
void write_exr(const std::string& path, const Image& image);
// Reads RGB(A), grey or alpha-only EXR files (tinyexr's LoadEXR), as float.
Image read_exr(const std::string& path);

// By extension, case-insensitive: .png, .pfm, .exr; anything else is an
// Error naming the file and the supported extensions.
void write_image(const std::string& path, const Image& image);
Image read_image(const std::string& path);

}  // namespace vkrt
