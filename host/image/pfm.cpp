// PFM (Portable Float Map): a text header "PF\n<width> <height>\n<scale>\n"
// then float32 RGB (or grey for "Pf") pixels, rows bottom to top; a negative
// scale means little-endian. We write little-endian RGB with scale -1.
#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "check.hpp"
#include "image/image.hpp"
#include "image/image_limits.hpp"
#include "io/output_path.hpp"

namespace vkrt {
namespace {

static_assert(std::endian::native == std::endian::little, "PFM I/O assumes a little-endian host");

float byte_swapped(float v) {
  uint32_t u;
  std::memcpy(&u, &v, 4);
  u = __builtin_bswap32(u);
  std::memcpy(&v, &u, 4);
  return v;
}

// The header's three tokens, each followed by one whitespace character.
struct PfmHeader {
  std::string magic;
  long long width = 0, height = 0;
  double scale = 0;
};

PfmHeader read_header(std::istream& in, const std::string& path) {
  PfmHeader h;
  in >> h.magic;
  if (!in || (h.magic != "PF" && h.magic != "Pf")) throw Error(path + ": not a PFM file (no PF/Pf header)");
  in >> h.width >> h.height;
  if (!in || h.width <= 0 || h.height <= 0)
    throw Error(path + ": bad PFM header: width and height must be positive integers");
  if (std::string problem = image_size_problem(uint64_t(h.width), uint64_t(h.height)); !problem.empty())
    throw Error(path + ": PFM " + problem);
  in >> h.scale;
  if (!in || h.scale == 0) throw Error(path + ": bad PFM header: the scale must be a non-zero number");
  if (!std::isspace(in.get())) throw Error(path + ": bad PFM header: no whitespace after the scale");
  return h;
}

}  // namespace

void write_pfm(const std::string& path, const Image& image) {
  CHECK(image.pixels.size() == size_t(image.width) * image.height);
  write_atomically(path, [&](const std::string& temporary) {
    std::FILE* out = std::fopen(temporary.c_str(), "wb");
    if (!out) throw Error("cannot write " + path + ": " + std::strerror(errno));
    const std::string header = "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1\n";
    bool ok = std::fwrite(header.data(), 1, header.size(), out) == header.size();
    std::vector<float> row(size_t(image.width) * 3);
    for (uint32_t y = image.height; ok && y-- > 0;) {  // bottom row first
      for (uint32_t x = 0; x < image.width; ++x) {
        const glm::vec4& p = image.at(x, y);
        row[3 * x + 0] = p.x;
        row[3 * x + 1] = p.y;
        row[3 * x + 2] = p.z;
      }
      ok = std::fwrite(row.data(), sizeof(float), row.size(), out) == row.size();
    }
    const int error = errno;
    const bool closed = std::fclose(out) == 0;
    if (!ok || !closed) throw Error("cannot write " + path + ": " + std::strerror(ok ? errno : error));
  });
}

Image read_pfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": no such file or cannot open it");
  PfmHeader h = read_header(in, path);
  const size_t channels = h.magic == "PF" ? 3 : 1;
  const size_t floats = size_t(h.width) * size_t(h.height) * channels;
  // The pixels must be in the file before they are allocated.
  const std::streamoff start = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff left = in.tellg() - start;
  in.seekg(start);
  if (start < 0 || left < std::streamoff(floats * sizeof(float))) {
    std::ostringstream msg;
    msg << path << ": truncated PFM: " << h.width << "x" << h.height << "x" << channels << " floats need "
        << floats * sizeof(float) << " bytes of pixels, the file has " << std::max<std::streamoff>(left, 0);
    throw Error(msg.str());
  }
  std::vector<float> data(floats);
  in.read(reinterpret_cast<char*>(data.data()), std::streamsize(floats * sizeof(float)));
  if (size_t(in.gcount()) != floats * sizeof(float)) throw Error(path + ": cannot read the PFM's pixels");
  if (h.scale > 0)  // big-endian
    for (float& v : data) v = byte_swapped(v);

  Image image{uint32_t(h.width), uint32_t(h.height), std::vector<glm::vec4>(size_t(h.width) * h.height)};
  for (size_t row = 0; row < size_t(h.height); ++row) {
    size_t y = size_t(h.height) - 1 - row;  // the file's first row is the bottom one
    for (size_t x = 0; x < size_t(h.width); ++x) {
      const float* p = &data[(row * size_t(h.width) + x) * channels];
      image.pixels[y * size_t(h.width) + x] =
          channels == 3 ? glm::vec4(p[0], p[1], p[2], 1.0f) : glm::vec4(p[0], p[0], p[0], 1.0f);
    }
  }
  return image;
}

}  // namespace vkrt
