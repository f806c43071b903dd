// Radiance .hdr (RGBE) files through stb_image (its implementation is
// compiled in host/scene/gltf_loader.cpp). A texel is three 8-bit mantissas
// and a shared exponent e: value = m * 2^(e - 136), 0 where e = 0
// (stb_image's decoding; G. Ward, "Real Pixels", Graphics Gems II, 1991).
//
// The file is read and its structure checked here before stb_image decodes
// it: stb_image reads a truncated file as zeros, and it loops for ever on a
// run-length scanline whose count byte is 0 (which is what a truncated RLE
// file gives it), so every scanline is walked first.
#include <algorithm>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <stb_image.h>

#include "check.hpp"
#include "image/image.hpp"
#include "image/image_limits.hpp"

namespace vkrt {
namespace {

struct HdrHeader {
  long width = 0, height = 0;
  size_t data_offset = 0;  // the first byte after the resolution line
};

// The header as stb_image reads it: "#?RADIANCE" or "#?RGBE", lines up to
// an empty one (one must be FORMAT=32-bit_rle_rgbe), then "-Y H +X W".
// A line is what stb_image's token reader makes of it, so that both read
// the same header (a fuzzed file once had a line starting with a NUL byte,
// which stb_image takes for the empty line and this parser did not): the
// bytes before '\n', at most 1023 of them (the rest of a longer line is
// skipped), as a C string (up to the first NUL).
HdrHeader parse_header(const std::string& bytes, const std::string& path) {
  constexpr size_t kStbLineLength = 1023;  // stb_image's STBI__HDR_BUFLEN - 1
  size_t pos = 0;
  auto next_line = [&](std::string& line) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) return false;
    line = bytes.substr(pos, std::min(end - pos, kStbLineLength));
    line.resize(std::min(line.size(), line.find('\0')));
    pos = end + 1;
    return true;
  };
  std::string line;
  if (!next_line(line) || (line != "#?RADIANCE" && line != "#?RGBE"))
    throw Error(path + ": not a Radiance HDR file (no '#?RADIANCE' or '#?RGBE' header)");
  bool rgbe = false;
  for (;;) {
    if (!next_line(line))
      throw Error(path + ": truncated Radiance HDR header (no empty line before the resolution)");
    if (line.empty()) break;
    if (line == "FORMAT=32-bit_rle_rgbe") rgbe = true;
  }
  if (!rgbe)
    throw Error(path + ": unsupported Radiance HDR format: no 'FORMAT=32-bit_rle_rgbe' line (XYZE is not read)");
  HdrHeader h;
  char y_sign = 0, x_sign = 0, y_axis = 0, x_axis = 0;
  if (!next_line(line) ||
      std::sscanf(line.c_str(), "%c%c %ld %c%c %ld", &y_sign, &y_axis, &h.height, &x_sign, &x_axis, &h.width) != 6)
    throw Error(path + ": bad Radiance HDR resolution line '" + line + "' (expected '-Y <height> +X <width>')");
  if (y_sign != '-' || y_axis != 'Y' || x_sign != '+' || x_axis != 'X')
    throw Error(path + ": Radiance HDR orientation '" + line + "' is not supported (only '-Y <height> +X <width>')");
  if (h.width < 1 || h.height < 1)
    throw Error(path + ": bad Radiance HDR size " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                " (width and height must be at least 1)");
  if (std::string problem = image_size_problem(uint64_t(h.width), uint64_t(h.height)); !problem.empty())
    throw Error(path + ": Radiance HDR " + problem);
  h.data_offset = pos;
  return h;
}

// Walks the scanlines as stb_image will: flat RGBE texels when the width is
// below 8 or at least 32768 or the first scanline does not start with the
// run-length marker (2, 2, width); else every scanline run-length encoded,
// one channel after the other, each as runs (count > 128: count - 128 copies
// of one byte) and dumps (count in 1..128: count bytes).
void check_scanlines(const std::string& bytes, const HdrHeader& h, const std::string& path) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  size_t pos = h.data_offset, end = bytes.size();
  auto truncated = [&](long y) {
    return Error(path + ": truncated Radiance HDR data: scanline " + std::to_string(y) + " of " +
                 std::to_string(h.height) + " ends past the end of the file (" + std::to_string(end) + " bytes)");
  };
  auto rle_marker = [&](size_t at) {
    return at + 4 <= end && p[at] == 2 && p[at + 1] == 2 && (p[at + 2] & 0x80) == 0;
  };
  bool flat = h.width < 8 || h.width >= 32768 || !rle_marker(pos);
  if (flat) {
    size_t need = size_t(h.width) * size_t(h.height) * 4;
    if (end - pos < need) throw truncated(long((end - pos) / (size_t(h.width) * 4)));
    return;
  }
  for (long y = 0; y < h.height; ++y) {
    if (pos + 4 > end) throw truncated(y);
    if (!rle_marker(pos))
      throw Error(path + ": Radiance HDR scanline " + std::to_string(y) +
                  " is not run-length encoded while the first one is (mixed scanlines are not read)");
    long len = long(p[pos + 2]) << 8 | p[pos + 3];
    if (len != h.width)
      throw Error(path + ": Radiance HDR scanline " + std::to_string(y) + " says width " + std::to_string(len) +
                  ", the header " + std::to_string(h.width));
    pos += 4;
    for (int channel = 0; channel < 4; ++channel)
      for (long x = 0; x < h.width;) {
        if (pos >= end) throw truncated(y);
        unsigned count = p[pos++];
        bool run = count > 128;
        long n = run ? long(count) - 128 : long(count);
        if (n == 0 || n > h.width - x)
          throw Error(path + ": bad run-length data in Radiance HDR scanline " + std::to_string(y) + " (a count of " +
                      std::to_string(n) + " at x " + std::to_string(x) + " of " + std::to_string(h.width) + ")");
        size_t payload = run ? 1 : size_t(n);
        if (end - pos < payload) throw truncated(y);
        pos += payload;
        x += n;
      }
  }
}

}  // namespace

Image read_hdr(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + (std::filesystem::exists(path) ? ": cannot open" : ": no such file"));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() > size_t(INT_MAX)) throw Error(path + ": Radiance HDR file larger than 2 GiB");
  HdrHeader h = parse_header(bytes, path);
  check_scanlines(bytes, h, path);

  int w = 0, ht = 0, channels = 0;
  const StbAllocationLimit limit{uint64_t(h.width), uint64_t(h.height)};
  float* rgba = stbi_loadf_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &w, &ht,
                                       &channels, 4);
  if (rgba == nullptr) throw Error(path + ": cannot read Radiance HDR: " + stbi_failure_reason());
  if (w != h.width || ht != h.height) {  // not seen since the header is read as stb_image reads it
    stbi_image_free(rgba);
    throw Error(path + ": Radiance HDR header read as " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                " here and as " + std::to_string(w) + "x" + std::to_string(ht) + " by stb_image");
  }
  Image image{uint32_t(w), uint32_t(ht), std::vector<glm::vec4>(size_t(w) * size_t(ht))};
  for (size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = {rgba[4 * i + 0], rgba[4 * i + 1], rgba[4 * i + 2], 1.0f};
  stbi_image_free(rgba);
  return image;
}

}  // namespace vkrt
