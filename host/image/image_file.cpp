// write_image / read_image: the file format chosen by the extension.
#include <algorithm>
#include <filesystem>

#include "check.hpp"
#include "image/image.hpp"
#include "io/output_path.hpp"

namespace vkrt {
namespace {

enum class Format { png, pfm, exr, hdr };

Format format_of(const std::string& path) {
  std::string ext = lowercase_extension(path);
  if (ext == ".png") return Format::png;
  if (ext == ".pfm") return Format::pfm;
  if (ext == ".exr") return Format::exr;
  if (ext == ".hdr") return Format::hdr;
  throw Error(path + ": unsupported image extension '" + ext + "' (supported: .png, .exr, .pfm; .hdr for reading)");
}

}  // namespace

void write_image(const std::string& path, const Image& image) {
  switch (format_of(path)) {
    case Format::png: return write_png(path, image);
    case Format::pfm: return write_pfm(path, image);
    case Format::exr: return write_exr(path, image);
    case Format::hdr: throw Error(path + ": writing Radiance .hdr is not supported (write .exr or .pfm)");
  }
}

Image read_image(const std::string& path) {
  switch (format_of(path)) {
    case Format::png: return read_png(path);
    case Format::pfm: return read_pfm(path);
    case Format::exr: return read_exr(path);
    case Format::hdr: return read_hdr(path);
  }
  CHECK(false);
  return {};
}

}  // namespace vkrt
