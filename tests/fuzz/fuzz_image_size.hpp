// Fuzz inputs whose header declares a large image (more than 2^22 pixels,
// 2048 x 2048) are skipped by the image and texture targets: a few hundred
// bytes of run-length data can declare 2^27 pixels, which vkrt decodes and
// mip-maps in seconds as it should (image/image_limits.hpp bounds them), but
// under ASan that outlasts libFuzzer's -timeout for hangs. The limits
// themselves are tested by the hostile-input corpus (tests/hostile_corpus).
#pragma once
#include <cstddef>
#include <cstdint>

#include <stb_image.h>

#include "image/stb_guard.hpp"

namespace vkrt::fuzz {

inline bool declares_large_image(const uint8_t* data, size_t size) {
  if (size > size_t(INT32_MAX) || !stb_input_problem(data, size).empty()) return false;  // vkrt refuses it first
  int w = 0, h = 0, channels = 0;
  return stbi_info_from_memory(data, int(size), &w, &h, &channels) && uint64_t(w) * uint64_t(h) > (uint64_t(1) << 22);
}

}  // namespace vkrt::fuzz
