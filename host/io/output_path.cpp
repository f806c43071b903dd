#include "io/output_path.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "check.hpp"

namespace vkrt {

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

void prepare_output_file(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw Error("an output file name is empty");
  fs::path p(path);
  if (p.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(p.parent_path(), ec);
    if (ec) throw Error("cannot write " + path + ": cannot make its folder " + p.parent_path().string() + ": " +
                        ec.message());
  }
  std::error_code ec;
  if (fs::is_directory(p, ec)) throw Error("cannot write " + path + ": it is a folder");
  const bool existed = fs::exists(p, ec);
  // Append mode: an existing file is opened but not truncated.
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (!f) throw Error("cannot write " + path + ": " + std::strerror(errno));
  std::fclose(f);
  if (!existed) fs::remove(p, ec);
}

}  // namespace vkrt
