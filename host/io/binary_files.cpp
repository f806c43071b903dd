#include "io/binary_files.hpp"

#include <bit>
#include <fstream>

#include "check.hpp"
#include "io/output_path.hpp"

static_assert(std::endian::native == std::endian::little, "the file formats are little-endian");

namespace vkrt {
namespace {

template <typename T>
std::vector<T> read_records(const std::string& path, size_t record_bytes, const char* what) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path + ": cannot open " + what + " file");
  auto bytes = size_t(in.tellg());
  if (bytes % record_bytes != 0)
    throw Error(path + ": size " + std::to_string(bytes) + " is not a multiple of the " +
                std::to_string(record_bytes) + "-byte " + what + " record");
  std::vector<T> out(bytes / sizeof(T));
  in.seekg(0);
  if (bytes && !in.read(reinterpret_cast<char*>(out.data()), std::streamsize(bytes)))
    throw Error(path + ": read error");
  return out;
}

// Atomically, every write checked (output_path.hpp).
void write_bytes(const std::string& path, const void* data, size_t bytes) { write_file(path, data, bytes); }

}  // namespace

std::vector<gpu::Ray> read_rays(const std::string& path) { return read_records<gpu::Ray>(path, 32, "ray"); }
void write_rays(const std::string& path, std::span<const gpu::Ray> rays) {
  write_bytes(path, rays.data(), rays.size_bytes());
}
std::vector<gpu::Hit> read_hits(const std::string& path) { return read_records<gpu::Hit>(path, 16, "hit"); }
void write_hits(const std::string& path, std::span<const gpu::Hit> hits) {
  write_bytes(path, hits.data(), hits.size_bytes());
}
void write_triangles(const std::string& path, std::span<const glm::vec3> positions) {
  static_assert(sizeof(glm::vec3) == 12);
  write_bytes(path, positions.data(), positions.size_bytes());
}
std::vector<glm::vec3> read_triangles(const std::string& path) {
  return read_records<glm::vec3>(path, 36, "triangle");
}

}  // namespace vkrt
