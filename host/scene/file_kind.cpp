#include "scene/file_kind.hpp"

#include <algorithm>

namespace vkrt {

std::string known_file_kind(const std::string& b) {
  auto starts = [&](const std::string& s) { return b.compare(0, s.size(), s) == 0; };
  if (starts("\x89PNG\r\n\x1a\n")) return "a PNG image";
  if (starts("\xff\xd8\xff")) return "a JPEG image";
  if (starts("GIF87a") || starts("GIF89a")) return "a GIF image";
  if (starts("BM")) return b.size() >= 14 && looks_binary(b) ? "a BMP image" : "";
  if (starts("RIFF") && b.size() >= 12 && b.compare(8, 4, "WEBP") == 0) return "a WebP image";
  if (starts("\x76\x2f\x31\x01")) return "an OpenEXR image";
  if (starts("#?RADIANCE") || starts("#?RGBE")) return "a Radiance HDR image";
  if (starts("glTF")) return "a binary glTF (.glb)";
  if (starts("ply\n") || starts("ply\r")) return "a PLY file";
  if (starts("%PDF")) return "a PDF document";
  if (starts("PK\x03\x04")) return "a ZIP archive";
  if (starts("\x1f\x8b")) return "a gzip archive";
  if (starts("\x7f" "ELF")) return "an ELF executable";
  return "";
}

bool looks_binary(const std::string& b) {
  const size_t n = std::min<size_t>(b.size(), 1 << 16);
  size_t control = 0;
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(b[i]);
    if (c == 0) return true;
    if (c < 32 && c != '\t' && c != '\n' && c != '\f' && c != '\r') ++control;
  }
  return control * 20 > n;
}

std::string file_kind_hint(const std::string& bytes) {
  const std::string kind = known_file_kind(bytes);
  if (!kind.empty()) return " (its first bytes are " + kind + ")";
  return looks_binary(bytes) ? " (binary data)" : "";
}

}  // namespace vkrt
