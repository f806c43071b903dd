// OpenEXR files through tinyexr (Debian's libtinyexr): RGBA float32.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <tinyexr.h>

#include "check.hpp"
#include "image/image.hpp"
#include "io/output_path.hpp"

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
  write_atomically(path, [&](const std::string& temporary) {
    int code = SaveEXR(&image.pixels[0].x, int(image.width), int(image.height), 4, 0, temporary.c_str(), &err);
    if (code != TINYEXR_SUCCESS) fail(path, "cannot write EXR", code, err);
  });
}

void write_exr_channels(const std::string& path, uint32_t width, uint32_t height, std::vector<ExrChannel> channels) {
  const size_t pixels = size_t(width) * height;
  if (pixels == 0 || channels.empty()) throw Error(path + ": cannot write an empty image as EXR");
  for (const ExrChannel& c : channels) {
    CHECK_MSG(c.values.size() == pixels, "EXR channel " + c.name + " has the wrong size");
    if (c.name.empty() || c.name.size() > 255) throw Error(path + ": bad EXR channel name '" + c.name + "'");
  }
  // EXR lists channels sorted by name (readers expect it).
  std::sort(channels.begin(), channels.end(), [](const ExrChannel& a, const ExrChannel& b) { return a.name < b.name; });
  EXRHeader header;
  InitEXRHeader(&header);
  EXRImage image;
  InitEXRImage(&image);
  std::vector<EXRChannelInfo> infos(channels.size());
  std::vector<int> types(channels.size(), TINYEXR_PIXELTYPE_FLOAT);
  std::vector<unsigned char*> planes;
  for (size_t i = 0; i < channels.size(); ++i) {
    std::snprintf(infos[i].name, sizeof infos[i].name, "%s", channels[i].name.c_str());
    planes.push_back(reinterpret_cast<unsigned char*>(channels[i].values.data()));
  }
  header.num_channels = int(channels.size());
  header.channels = infos.data();
  header.pixel_types = types.data();
  header.requested_pixel_types = types.data();
  header.compression_type = width >= 16 && height >= 16 ? TINYEXR_COMPRESSIONTYPE_ZIP : TINYEXR_COMPRESSIONTYPE_NONE;
  image.num_channels = int(channels.size());
  image.images = planes.data();
  image.width = int(width);
  image.height = int(height);
  const char* err = nullptr;
  write_atomically(path, [&](const std::string& temporary) {
    int code = SaveEXRImageToFile(&image, &header, temporary.c_str(), &err);
    if (code != TINYEXR_SUCCESS) fail(path, "cannot write EXR", code, err);
  });
}

std::map<std::string, std::vector<float>> read_exr_channels(const std::string& path, uint32_t& width,
                                                            uint32_t& height) {
  if (!std::filesystem::exists(path)) throw Error(path + ": no such file");
  EXRVersion version;
  if (ParseEXRVersionFromFile(&version, path.c_str()) != TINYEXR_SUCCESS) throw Error(path + ": not an EXR file");
  EXRHeader header;
  InitEXRHeader(&header);
  const char* err = nullptr;
  int code = ParseEXRHeaderFromFile(&header, &version, path.c_str(), &err);
  if (code != TINYEXR_SUCCESS) fail(path, "cannot read EXR", code, err);
  for (int i = 0; i < header.num_channels; ++i) header.requested_pixel_types[i] = TINYEXR_PIXELTYPE_FLOAT;
  EXRImage image;
  InitEXRImage(&image);
  code = LoadEXRImageFromFile(&image, &header, path.c_str(), &err);
  if (code != TINYEXR_SUCCESS) {
    FreeEXRHeader(&header);
    fail(path, "cannot read EXR", code, err);
  }
  width = uint32_t(image.width);
  height = uint32_t(image.height);
  std::map<std::string, std::vector<float>> out;
  const size_t pixels = size_t(image.width) * image.height;
  for (int i = 0; i < header.num_channels; ++i) {
    const float* p = reinterpret_cast<const float*>(image.images ? image.images[i] : nullptr);
    if (p) out[header.channels[i].name].assign(p, p + pixels);
  }
  FreeEXRImage(&image);
  FreeEXRHeader(&header);
  return out;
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
