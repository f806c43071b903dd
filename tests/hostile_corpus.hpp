// The hostile-input corpus (issue 14, item 8): scene files built here, each
// a valid base document with one defect (or a valid file that must render),
// and what vkrt must say about it. Free of gtest and Vulkan: the test suite
// (tests/test_hostile_input.cpp) runs the vkrt binary on every case, and the
// fuzz seed writer (tests/fuzz) writes the same files as a seed corpus.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace vkrt::test {

struct HostileFile {
  std::string path;   // relative to the case's folder (may contain '/')
  std::string bytes;
};

struct HostileCase {
  std::string name;  // [A-Za-z0-9_]+, unique: a test name and a folder name
  // files[0] is the scene file handed to vkrt; the others are what it refers to.
  std::vector<HostileFile> files;
  // Symbolic links made in the case's folder: link path (relative) -> target
  // (relative to the link, or absolute).
  std::vector<std::pair<std::string, std::string>> symlinks;
  bool valid = false;  // true: loads and renders
  // When !valid: a substring the error message must contain, naming the problem.
  std::string error;
  // When valid: a substring vkrt's output must contain (a warning such as
  // an undecodable texture's); empty: nothing checked.
  std::string warning;
};

// Every case, in a fixed order (deterministic bytes).
std::vector<HostileCase> hostile_corpus();

// Writes the case's files (making their folders) and links under `folder`,
// which is created if absent. Nothing is written outside `folder`: links
// that leave it point at what exists anyway (/, /etc/passwd).
void write_hostile_case(const HostileCase& c, const std::filesystem::path& folder);

// Bytes the cases are made of, for tests of their own:
// a PNG of width x height RGBA8 pixels whose one IDAT chunk is `zlib`;
std::string png_file(uint32_t width, uint32_t height, const std::string& zlib);
// a zlib stream of `bytes` zeros in one dynamic-Huffman deflate block that
// codes each 258-byte copy in 2 bits (1 GiB in 1 MB: a "zip bomb").
std::string zlib_zeros(uint64_t bytes);

}  // namespace vkrt::test
