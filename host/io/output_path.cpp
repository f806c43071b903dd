#include "io/output_path.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <unistd.h>
#include <vector>

#include "check.hpp"

namespace vkrt {

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

namespace {
std::vector<std::filesystem::path> g_made_folders;  // in the order made: parents first
}  // namespace

void prepare_output_file(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw Error("an output file name is empty");
  fs::path p(path);
  if (p.has_parent_path()) {
    std::error_code ec;
    std::vector<fs::path> missing;
    for (fs::path f = p.parent_path(); !f.empty() && !fs::exists(f, ec); f = f.parent_path()) {
      missing.push_back(f);
      if (f == f.parent_path()) break;
    }
    g_made_folders.insert(g_made_folders.end(), missing.rbegin(), missing.rend());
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

void write_atomically(const std::string& path, const std::function<void(const std::string& temporary)>& write) {
  namespace fs = std::filesystem;
  fs::path p(path);
  const std::string temporary =
      (p.parent_path() / ("." + p.filename().string() + ".vkrt-" + std::to_string(::getpid()) + ".tmp")).string();
  std::error_code ec;
  try {
    write(temporary);
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
  fs::rename(temporary, p, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw Error("cannot write " + path + ": " + ec.message());
  }
}

void write_file(const std::string& path, const void* data, size_t bytes) {
  write_atomically(path, [&](const std::string& temporary) {
    std::FILE* f = std::fopen(temporary.c_str(), "wb");
    if (!f) throw Error("cannot write " + path + ": " + std::strerror(errno));
    const size_t written = std::fwrite(data, 1, bytes, f);
    const int write_error = errno;
    const int closed = std::fclose(f);  // flushes: a full disk may show only here
    if (written != bytes || closed != 0)
      throw Error("cannot write " + path + ": " + std::strerror(written != bytes ? write_error : errno));
  });
}

void write_text_file(const std::string& path, const std::string& text) { write_file(path, text.data(), text.size()); }

void remove_empty_output_folders() {
  std::error_code ec;
  for (auto it = g_made_folders.rbegin(); it != g_made_folders.rend(); ++it)
    if (std::filesystem::is_empty(*it, ec)) std::filesystem::remove(*it, ec);
  g_made_folders.clear();
}

}  // namespace vkrt
