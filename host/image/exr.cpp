// OpenEXR files through tinyexr (Debian's libtinyexr): RGBA float32.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <tinyexr.h>

#include "check.hpp"
#include "image/image.hpp"
#include "image/image_limits.hpp"
#include "io/output_path.hpp"

namespace vkrt {
namespace {

[[noreturn]] void fail(const std::string& path, const char* what, int code, const char* err) {
  std::string message = path + ": " + what + " (tinyexr error " + std::to_string(code) + (err ? ": " + std::string(err) : "") + ")";
  if (err) FreeEXRErrorMessage(err);
  throw Error(message);
}

// The header's data window and channels against image_limits.hpp, before
// tinyexr allocates the pixels: at most as many floats as the largest RGBA
// image has.
void check_size(const std::string& path, const EXRHeader& header) {
  const EXRBox2i& w = header.data_window;
  const int64_t width = int64_t(w.max_x) - w.min_x + 1, height = int64_t(w.max_y) - w.min_y + 1;
  if (width < 1 || height < 1)
    throw Error(path + ": bad EXR data window " + std::to_string(width) + "x" + std::to_string(height));
  if (std::string problem = image_size_problem(uint64_t(width), uint64_t(height)); !problem.empty())
    throw Error(path + ": EXR " + problem);
  if (header.num_channels < 1 || uint64_t(header.num_channels) * uint64_t(width * height) > 4 * kMaxImagePixels)
    throw Error(path + ": EXR of " + std::to_string(width) + "x" + std::to_string(height) + " pixels has " +
                std::to_string(header.num_channels) + " channels, more values than vkrt's image limit (" +
                std::to_string(4 * kMaxImagePixels) + " values: 4 channels of " + std::to_string(kMaxImagePixels) +
                " pixels)");
}

// Parses the version and header and checks its size (check_size); the
// caller frees the header once this returns.
void parse_checked_header(const std::string& path, EXRVersion& version, EXRHeader& header) {
  if (!std::filesystem::exists(path)) throw Error(path + ": no such file");
  if (ParseEXRVersionFromFile(&version, path.c_str()) != TINYEXR_SUCCESS)
    throw Error(path + ": cannot read EXR: not an OpenEXR file (no EXR magic and version)");
  InitEXRHeader(&header);
  const char* err = nullptr;
  int code = ParseEXRHeaderFromFile(&header, &version, path.c_str(), &err);
  if (code != TINYEXR_SUCCESS) {
    FreeEXRHeader(&header);  // tinyexr may have filled part of it (its channels) before it failed
    fail(path, "cannot read EXR", code, err);
  }
  try {
    check_size(path, header);
  } catch (...) {
    FreeEXRHeader(&header);
    throw;
  }
}

}  // namespace

namespace {

// Encodes in memory, then writes the bytes with every write checked
// (write_file: atomically, the temporary removed on failure); tinyexr's
// own file writer does not check its fclose, so a full disk could leave a
// short file reported as written.
void save_exr(const std::string& path, uint32_t width, uint32_t height, std::vector<ExrChannel> channels,
              int compression) {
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
  header.compression_type = compression;
  image.num_channels = int(channels.size());
  image.images = planes.data();
  image.width = int(width);
  image.height = int(height);
  const char* err = nullptr;
  unsigned char* bytes = nullptr;
  const size_t size = SaveEXRImageToMemory(&image, &header, &bytes, &err);
  if (size == 0 || bytes == nullptr) fail(path, "cannot write EXR", TINYEXR_ERROR_SERIALZATION_FAILED, err);
  try {
    write_file(path, bytes, size);
  } catch (...) {
    std::free(bytes);
    throw;
  }
  std::free(bytes);
}

}  // namespace

// The channels in EXR order (A, B, G, R), 32-bit float, ZIP compressed
// unless both sides are below 16 (as tinyexr's SaveEXR writes them).
void write_exr(const std::string& path, const Image& image) {
  CHECK(image.pixels.size() == size_t(image.width) * image.height);
  if (image.pixels.empty()) throw Error(path + ": cannot write an empty image as EXR");
  std::vector<ExrChannel> channels = {{"R", {}}, {"G", {}}, {"B", {}}, {"A", {}}};
  for (ExrChannel& c : channels) c.values.reserve(image.pixels.size());
  for (const glm::vec4& p : image.pixels)
    for (int k = 0; k < 4; ++k) channels[size_t(k)].values.push_back(p[k]);
  const bool small = image.width < 16 && image.height < 16;
  save_exr(path, image.width, image.height, std::move(channels),
           small ? TINYEXR_COMPRESSIONTYPE_NONE : TINYEXR_COMPRESSIONTYPE_ZIP);
}

void write_exr_channels(const std::string& path, uint32_t width, uint32_t height, std::vector<ExrChannel> channels) {
  const size_t pixels = size_t(width) * height;
  if (pixels == 0 || channels.empty()) throw Error(path + ": cannot write an empty image as EXR");
  for (const ExrChannel& c : channels) {
    CHECK_MSG(c.values.size() == pixels, "EXR channel " + c.name + " has the wrong size");
    if (c.name.empty() || c.name.size() > 255) throw Error(path + ": bad EXR channel name '" + c.name + "'");
  }
  save_exr(path, width, height, std::move(channels),
           width >= 16 && height >= 16 ? TINYEXR_COMPRESSIONTYPE_ZIP : TINYEXR_COMPRESSIONTYPE_NONE);
}

std::map<std::string, std::vector<float>> read_exr_channels(const std::string& path, uint32_t& width,
                                                            uint32_t& height) {
  EXRVersion version;
  EXRHeader header;
  parse_checked_header(path, version, header);
  const char* err = nullptr;
  int code = TINYEXR_SUCCESS;
  // Half and float channels are read as float. A 32-bit unsigned channel
  // must be requested as itself (tinyexr asserts otherwise, and Debian's
  // libtinyexr keeps its asserts: a fuzzed file once aborted here); its
  // values are converted to float below.
  for (int i = 0; i < header.num_channels; ++i)
    header.requested_pixel_types[i] =
        header.pixel_types[i] == TINYEXR_PIXELTYPE_UINT ? TINYEXR_PIXELTYPE_UINT : TINYEXR_PIXELTYPE_FLOAT;
  EXRImage image;
  InitEXRImage(&image);
  // tinyexr (1.0.1) allocates the channel planes before it decodes the
  // chunks, and sets num_channels only once all decoded: when one fails,
  // its own FreeEXRImage frees no plane. Set beforehand, it frees them all.
  image.num_channels = header.num_channels;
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
    const unsigned char* plane = image.images ? image.images[i] : nullptr;
    if (!plane) continue;
    std::vector<float>& values = out[header.channels[i].name];
    if (header.requested_pixel_types[i] == TINYEXR_PIXELTYPE_UINT) {
      const auto* u = reinterpret_cast<const uint32_t*>(plane);
      values.resize(pixels);
      for (size_t k = 0; k < pixels; ++k) values[k] = float(u[k]);
    } else {
      const float* p = reinterpret_cast<const float*>(plane);
      values.assign(p, p + pixels);
    }
  }
  FreeEXRImage(&image);
  FreeEXRHeader(&header);
  return out;
}

Image read_exr(const std::string& path) {
  {
    EXRVersion version;
    EXRHeader header;
    parse_checked_header(path, version, header);
    FreeEXRHeader(&header);
  }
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
