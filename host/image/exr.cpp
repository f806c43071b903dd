// OpenEXR files through tinyexr (Debian's libtinyexr): RGBA float32.
#include <cstdlib>
#include <filesystem>

#include <tinyexr.h>

#include "check.hpp"
#include "image/image.hpp"

namespace vkrt {
namespace {

[[noreturn]] void fail(const std::string& path, const char* what, int code, const char* err) {
  std::string message = path + ": " + what + " (tinyexr error " + std::to_string(code) + (err ? ": " + std::string(err) : "") + ")";
  if (err) FreeEXRErrorMessage(err);
  throw Error(message);
}

}  // namespace

void write_exr(const std::string& path, const Image& image) {
  CHECK(image.pixels.size() == size_t(image.width) * image.height);
  if (image.pixels.empty()) throw Error(path + ": cannot write an empty image as EXR");
  const char* err = nullptr;
  // SaveEXR takes interleaved RGBA, writes the channels in EXR order (A, B,
  // G, R), 32-bit float (save_as_fp16 = 0), ZIP compressed (none below 16x16).
  int code = SaveEXR(&image.pixels[0].x, int(image.width), int(image.height), 4, 0, path.c_str(), &err);
  if (code != TINYEXR_SUCCESS) fail(path, "cannot write EXR", code, err);
}

Image read_exr(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": no such file");
  float* rgba = nullptr;
  int w = 0, h = 0;
  const char* err = nullptr;
  int code = LoadEXR(&rgba, &w, &h, path.c_str(), &err);
  if (code != TINYEXR_SUCCESS) fail(path, "cannot read EXR", code, err);
  Image image{uint32_t(w), uint32_t(h), std::vector<glm::vec4>(size_t(w) * h)};
  for (size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = {rgba[4 * i + 0], rgba[4 * i + 1], rgba[4 * i + 2], rgba[4 * i + 3]};
  std::free(rgba);
  return image;
}

}  // namespace vkrt
