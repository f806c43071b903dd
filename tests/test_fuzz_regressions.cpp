// Inputs that made a fuzz target fail (tools/fuzz, tests/fuzz), kept in
// tests/data/fuzz-regressions/TARGET/ (which also seeds that target): each
// now gives the error or warning that names its problem, through every path
// that reads such a file. Some failures were only visible to a sanitizer (a
// leak, an overflow inside an object): those cases fail in tools/test
// --sanitize without their fix, and elsewhere check the message.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include <gtest/gtest.h>

#include "gltf_doc.hpp"
#include "image/image.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/mesh_files.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

namespace fs = std::filesystem;
using test::expect_error;

const fs::path kFolder = fs::path(VKRT_SOURCE_DIR) / "tests/data/fuzz-regressions";

std::string regression(const std::string& name) {
  std::ifstream f(kFolder / name, std::ios::binary);
  EXPECT_TRUE(f) << "missing " << (kFolder / name);
  return std::string((std::istreambuf_iterator<char>(f)), {});
}

std::string copy_to_temp(const std::string& name, const std::string& as) {
  const std::string path = test::temp_path("fuzz-regressions/" + as);
  fs::create_directories(fs::path(path).parent_path());
  fs::copy_file(kFolder / name, path, fs::copy_options::overwrite_existing);
  return path;
}

// A one-triangle glTF whose material's base colour texture is `image`.
std::string textured_gltf(const std::string& image, const char* mime) {
  loader_test::Doc d;
  const int texture = d.texture("");
  d.j["images"][0]["uri"] = std::string("data:") + mime + ";base64," + loader_test::base64(image);
  d.push("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", texture}}}}}});
  d.triangle_mesh(d.positions(loader_test::kTri))["material"] = 0;
  return d.text();
}

bool any_contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const std::string& l : lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}

// Every kept input has a case below: a new one without its test fails here.
TEST(FuzzRegressions, EveryKeptInputHasACase) {
  const std::set<std::string> covered = {
      "gltf/jpeg-huffman-table-over-256.glb", "texture/jpeg-huffman-table-over-256.jpg",
      "image/exr-header-parse-fails.exr", "image/exr-chunk-fails-to-decode.exr"};
  std::set<std::string> kept;
  for (const auto& e : fs::recursive_directory_iterator(kFolder))
    if (e.is_regular_file()) kept.insert(fs::relative(e.path(), kFolder).generic_string());
  EXPECT_EQ(kept, covered);
}

// fuzz_texture and fuzz_gltf: a JPEG whose Huffman table's 16 code counts add
// up to more than 256 made stb_image 2.27 write past the table's arrays
// (UBSan: index 257 out of bounds for stbi_uc[257], in stbi__build_huffman)
// over the decoder's state. image/stb_guard.hpp refuses it before stb reads
// it, in each path that hands stb a file: glTF textures, read_png, OBJ map_Kd.
TEST(FuzzRegressions, JpegHuffmanTableOver256CodesIsRefused) {
  const std::string jpeg = regression("texture/jpeg-huffman-table-over-256.jpg");
  GltfLoadOptions strict;
  strict.strict = true;
  expect_error([&] { load_gltf_text(textured_gltf(jpeg, "image/jpeg"), "huffman.gltf", strict); },
               {"huffman.gltf", "image 0", "corrupt JPEG", "Huffman table of"});
  const Scene lenient = load_gltf_text(textured_gltf(jpeg, "image/jpeg"), "huffman.gltf");
  EXPECT_TRUE(any_contains(lenient.warnings, "Huffman table of")) << ::testing::PrintToString(lenient.warnings);
  EXPECT_TRUE(lenient.textures.empty());

  const std::string png = copy_to_temp("texture/jpeg-huffman-table-over-256.jpg", "huffman.png");
  expect_error([&] { read_image(png); }, {png, "corrupt JPEG", "Huffman table of"});

  const std::string obj = test::temp_path("fuzz-regressions/obj/huffman.obj");
  fs::create_directories(fs::path(obj).parent_path());
  std::ofstream(obj) << "mtllib huffman.mtl\nusemtl m\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n";
  std::ofstream(fs::path(obj).parent_path() / "huffman.mtl") << "newmtl m\nKd 1 1 1\nmap_Kd huffman.jpg\n";
  fs::copy_file(kFolder / "texture/jpeg-huffman-table-over-256.jpg", fs::path(obj).parent_path() / "huffman.jpg",
                fs::copy_options::overwrite_existing);
  expect_error([&] { load_obj(obj, strict); }, {obj, "huffman.jpg", "Huffman table of"});
}

// The glTF target's own find: the same JPEG inside a .glb's BIN chunk.
TEST(FuzzRegressions, GlbWithTheCorruptJpegLoadsWithAWarning) {
  const Scene s = load_gltf_text(regression("gltf/jpeg-huffman-table-over-256.glb"), "huffman.glb");
  EXPECT_TRUE(any_contains(s.warnings, "Huffman table of")) << ::testing::PrintToString(s.warnings);
}

// fuzz_image: an EXR header that tinyexr parses part of before it fails
// (an attribute list cut short) left the channels it had allocated; read_exr
// now frees the header on that path too (LeakSanitizer in --sanitize).
TEST(FuzzRegressions, ExrHeaderThatFailsToParseIsAnErrorAndFreed) {
  const std::string path = copy_to_temp("image/exr-header-parse-fails.exr", "header.exr");
  expect_error([&] { read_image(path); }, {path, "cannot read EXR"});
  uint32_t w = 0, h = 0;
  expect_error([&] { read_exr_channels(path, w, h); }, {path, "cannot read EXR"});
}

// fuzz_image: an EXR whose chunk fails to decode: tinyexr 1.0.1 lost the
// channel planes it had allocated (it frees them by a count it sets only on
// success). read_exr_channels sets that count first (LeakSanitizer in
// --sanitize); read_exr's LoadEXR cannot, so its leak is suppressed
// (tests/sanitize/sanitizer_defaults.cpp).
TEST(FuzzRegressions, ExrChunkThatFailsToDecodeIsAnErrorAndFreed) {
  const std::string path = copy_to_temp("image/exr-chunk-fails-to-decode.exr", "chunk.exr");
  uint32_t w = 0, h = 0;
  expect_error([&] { read_exr_channels(path, w, h); }, {path, "cannot read EXR"});
  expect_error([&] { read_image(path); }, {path, "cannot read EXR"});
}

}  // namespace
}  // namespace vkrt
