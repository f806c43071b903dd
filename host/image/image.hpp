// Linear float RGBA images and their PNG output (8-bit, clamped, sRGB-encoded).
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
};

uint8_t linear_to_srgb8(float linear);
// Throws vkrt::Error naming the file when it cannot be written.
void write_png(const std::string& path, const Image& image);

}  // namespace vkrt
