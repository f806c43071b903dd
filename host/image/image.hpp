// Linear float RGBA images and their files: PNG (8-bit, sRGB-encoded), PFM
// and OpenEXR (32-bit float, linear); Radiance .hdr (RGBE) for reading. docs/formats.md gives the layouts.
// Every reader and writer throws vkrt::Error naming the file and the problem.
#pragma once
#include <array>
#include <cstdint>
#include <map>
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
// The 8-bit sRGB code of a linear value, rounded from the exact transfer
// function (clamped to [0, 1], NaN -> 0): the number of thresholds <= the
// value. thresholds[k] is the smallest float whose exact encoding * 255 is
// at least k + 0.5. The display pass (GPU) uses the same table, so both
// encode every float alike.
uint8_t linear_to_srgb8(float linear);
const std::array<float, 255>& srgb8_thresholds();

// PNG: RGBA 8-bit, colour clamped and sRGB-encoded, alpha clamped and linear.
void write_png(const std::string& path, const Image& image);
// PNG of already encoded pixels (RGBA8 packed as r | g << 8 | b << 16 | a << 24).
void write_png_rgba8(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint32_t>& rgba8);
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

// A multi-channel EXR (layers as compositing tools name them: "R", "G",
// "B", "A" for the beauty image, "layer.X" for the others), 32-bit float,
// channels sorted by name as the format wants; one value per pixel, row-major.
struct ExrChannel {
  std::string name;
  std::vector<float> values;
};
void write_exr_channels(const std::string& path, uint32_t width, uint32_t height, std::vector<ExrChannel> channels);
// Every channel of a scanline EXR file, by name.
std::map<std::string, std::vector<float>> read_exr_channels(const std::string& path, uint32_t& width, uint32_t& height);

// Radiance .hdr (RGBE, "#?RADIANCE" or "#?RGBE" header, -Y H +X W
// orientation, flat or RLE scanlines) via stb_image's stbi_loadf: linear
// float, alpha 1. Reading only.
Image read_hdr(const std::string& path);

// By extension, case-insensitive: .png, .pfm, .exr, and .hdr for reading;
// anything else is an Error naming the file and the supported extensions.
void write_image(const std::string& path, const Image& image);
Image read_image(const std::string& path);

}  // namespace vkrt
