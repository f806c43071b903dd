// For the fuzz targets whose readers take a path (images, OBJ, PLY): the
// input's bytes as a file in a folder of this process's own, rewritten for
// every input. The folder holds nothing else, so an OBJ's mtllib or map_Kd
// finds no file beside it.
#pragma once
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "check.hpp"

namespace vkrt::fuzz {

class InputFile {
 public:
  InputFile() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/vkrt-fuzz-XXXXXX";
    CHECK_MSG(mkdtemp(pattern.data()) != nullptr, "cannot make a folder for the fuzz input under " + pattern);
    folder_ = pattern;
  }
  ~InputFile() {
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
  }

  // Writes the input as folder/input<extension> and returns that path.
  std::string write(const uint8_t* data, size_t size, const std::string& extension) {
    const std::string path = folder_ + "/input" + extension;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    CHECK_MSG(f != nullptr, "cannot write the fuzz input " + path);
    const bool ok = size == 0 || std::fwrite(data, 1, size, f) == size;
    CHECK_MSG(std::fclose(f) == 0 && ok, "cannot write the fuzz input " + path);
    return path;
  }

 private:
  std::string folder_;
};

}  // namespace vkrt::fuzz
