#include "image/rgba8_decode.hpp"

#include <climits>
#include <span>

// stb_image's implementation is compiled in scene/gltf_loader.cpp (tinygltf).
#include <stb_image.h>

#include "image/image_limits.hpp"
#include "image/stb_guard.hpp"

namespace vkrt {

std::string decode_rgba8(const uint8_t* file_bytes, size_t file_size, const std::string& decoder_failure,
                         uint32_t& width, uint32_t& height, std::vector<uint8_t>& rgba8) {
  if (file_size > size_t(INT_MAX)) return "is larger than 2 GiB";
  if (std::string problem = stb_input_problem(file_bytes, file_size); !problem.empty()) return problem;
  if (uint64_t pw = 0, ph = 0; png_declared_size(file_bytes, file_size, pw, ph))
    if (std::string problem = image_size_problem(pw, ph); !problem.empty()) return problem;
  std::vector<uint8_t> storage;
  const std::span<const uint8_t> bytes = stb_bytes(file_bytes, file_size, storage);
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels))
    return decoder_failure + stbi_failure_reason();
  if (std::string problem = image_size_problem(uint64_t(w), uint64_t(h)); !problem.empty()) return problem;
  const StbAllocationLimit limit{uint64_t(w), uint64_t(h)};
  stbi_uc* pixels = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 4);
  if (pixels == nullptr) return decoder_failure + stbi_failure_reason();
  width = uint32_t(w);
  height = uint32_t(h);
  rgba8.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
  stbi_image_free(pixels);
  return "";
}

}  // namespace vkrt
