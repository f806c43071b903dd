#include "image/image_limits.hpp"

#include <cstdlib>
#include <cstring>
#include <limits>

namespace vkrt {

namespace {
thread_local size_t g_stbi_limit = std::numeric_limits<size_t>::max();
}  // namespace

std::string image_size_problem(uint64_t width, uint64_t height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width == 0 || height == 0) return "declares " + size + " pixels: an empty image";
  if (width <= kMaxImageSide && height <= kMaxImageSide && width * height <= kMaxImagePixels) return "";
  return "declares " + size + " pixels, beyond vkrt's image limit (at most " + std::to_string(kMaxImageSide) +
         " pixels a side and " + std::to_string(kMaxImagePixels) + " pixels in all)";
}

bool png_declared_size(const uint8_t* bytes, size_t size, uint64_t& width, uint64_t& height) {
  static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size < 24 || std::memcmp(bytes, signature, 8) != 0 || std::memcmp(bytes + 12, "IHDR", 4) != 0) return false;
  auto be32 = [&](size_t at) {
    return uint64_t(bytes[at]) << 24 | uint64_t(bytes[at + 1]) << 16 | uint64_t(bytes[at + 2]) << 8 | bytes[at + 3];
  };
  width = be32(16);
  height = be32(20);
  return true;
}

StbAllocationLimit::StbAllocationLimit(uint64_t width, uint64_t height) : previous_(g_stbi_limit) {
  const uint64_t pixels = width <= kMaxImageSide && height <= kMaxImageSide ? width * height : kMaxImagePixels;
  g_stbi_limit = size_t(16 * pixels + (uint64_t(1) << 20));
}

StbAllocationLimit::~StbAllocationLimit() { g_stbi_limit = previous_; }

void* stbi_limited_malloc(size_t bytes) { return bytes > g_stbi_limit ? nullptr : std::malloc(bytes); }

void* stbi_limited_realloc(void* p, size_t bytes) {
  return bytes > g_stbi_limit ? nullptr : std::realloc(p, bytes);
}

void stbi_limited_free(void* p) { std::free(p); }

}  // namespace vkrt
