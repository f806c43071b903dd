// PNG or JPEG bytes from a file other people made (a glTF texture, an
// OBJ's map_Kd, vkrt compare's PNG inputs) decoded to RGBA8, with every
// check vkrt makes before stb_image sees them: the stb_image defects it
// guards (image/stb_guard.hpp), the size the header declares
// (image/image_limits.hpp), and stb_image's allocations bounded by that
// size.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vkrt {

// Fills width, height and rgba8 (row-major, top row first; stb_image
// expands 1 to 3 channels to RGBA, grey to RGB with opaque alpha, 16-bit
// channels to 8-bit) and returns "", or returns the problem as a phrase to
// follow the file's or image's name: "is a corrupt JPEG: …", "declares
// 100000x100000 pixels, beyond …", or `decoder_failure` followed by
// stb_image's reason ("outofmem", "bad png sig", …). Thread-safe:
// stb_image keeps its failure reason per thread.
std::string decode_rgba8(const uint8_t* bytes, size_t size, const std::string& decoder_failure, uint32_t& width,
                         uint32_t& height, std::vector<uint8_t>& rgba8);

}  // namespace vkrt
