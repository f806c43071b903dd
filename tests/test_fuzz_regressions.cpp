// Inputs that made a fuzz target fail (tools/fuzz, tests/fuzz), kept in
// tests/data/fuzz-regressions/TARGET/ (which also seeds that target): each
// now gives the error or warning that names its problem, through every path
// that reads such a file. Some failures were only visible to a sanitizer (a
// leak, an overflow inside an object): those cases fail in tools/test
// --sanitize without their fix, and elsewhere check the message.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <span>

#include <gtest/gtest.h>

#include "gltf_doc.hpp"
#include "image/image.hpp"
#include "image/stb_guard.hpp"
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
      "image/exr-header-parse-fails.exr", "image/exr-chunk-fails-to-decode.exr", "image/png-empty-first-idat.png",
      "image/hdr-header-line-starting-with-nul.hdr", "image/exr-uint-channel-read-as-float.exr",
      "mesh/riff-shorter-than-its-header.obj"};
  std::set<std::string> kept;
  for (const auto& e : fs::recursive_directory_iterator(kFolder))
    if (e.is_regular_file()) kept.insert(fs::relative(e.path(), kFolder).generic_string());
  EXPECT_EQ(kept, covered);
}

// fuzz_mesh: an OBJ file of the 7 bytes "RIFF" + 3, shorter than a RIFF
// header, made the format guess (scene/file_kind.cpp: is it a WebP?)
// compare bytes 8 to 11 of it: std::out_of_range, not a vkrt::Error. It is
// now refused as any other file that is not OBJ.
TEST(FuzzRegressions, ObjShorterThanARiffHeaderIsAnError) {
  const std::string obj = copy_to_temp("mesh/riff-shorter-than-its-header.obj", "riff.obj");
  EXPECT_EQ(regression("mesh/riff-shorter-than-its-header.obj").size(), 7u);
  try {
    load_obj(obj);
    ADD_FAILURE() << "no error loading " << obj;
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(obj + ": ", 0), 0u) << e.what();
  }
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

// fuzz_image: a PNG whose first IDAT chunk is empty made stb_image 2.27
// call memcpy(NULL, src, 0) (UBSan: null pointer passed as argument 1, in
// stbi__getn); this one's next chunk then runs past the end. stb is now
// given the file without its empty IDAT chunks (image/stb_guard.hpp), so
// it fails on the broken chunk, in every path that decodes a PNG.
TEST(FuzzRegressions, PngWithAnEmptyFirstIdatIsAnErrorWithoutUndefinedBehaviour) {
  const std::string path = copy_to_temp("image/png-empty-first-idat.png", "empty-idat.png");
  expect_error([&] { read_image(path); }, {path, "cannot read PNG"});
  const std::string png = regression("image/png-empty-first-idat.png");
  GltfLoadOptions strict;
  strict.strict = true;
  expect_error([&] { load_gltf_text(textured_gltf(png, "image/png"), "empty-idat.gltf", strict); },
               {"empty-idat.gltf", "image 0", "cannot be decoded"});
}

// fuzz_image: a Radiance HDR header line that starts with a NUL byte ends
// stb_image's header (it reads lines as C strings: an empty one), while
// read_hdr read on to the next real empty line and took a later resolution
// line (2x1) than stb_image (1x1): its CHECK that both agree aborted. The
// header is now read line by line as stb_image reads it, so this file is
// the 1x1 image stb_image decodes; a disagreement would be an error.
TEST(FuzzRegressions, HdrHeaderIsReadAsStbImageReadsIt) {
  const std::string path = copy_to_temp("image/hdr-header-line-starting-with-nul.hdr", "nul-line.hdr");
  const Image nul = read_image(path);
  EXPECT_EQ(nul.width, 1u);
  EXPECT_EQ(nul.height, 1u);
  // The texel is the 4 bytes after "-Y 1 +X 1\n": "\n-Y " as RGBE, m * 2^(e - 136).
  const float scale = std::ldexp(1.0f, ' ' - 136);
  EXPECT_EQ(nul.pixels[0], glm::vec4(float('\n') * scale, float('-') * scale, float('Y') * scale, 1.0f));

  // stb_image keeps the first 1023 bytes of a line: this resolution line's
  // width is "25" of "256" that crosses byte 1023.
  const std::string long_line = test::temp_path("fuzz-regressions/long-line.hdr");
  std::string resolution = "-Y 1" + std::string(1014, ' ') + "+X 256";
  ASSERT_EQ(resolution.find("256"), 1021u);
  std::string data;
  for (int x = 0; x < 25; ++x) data += std::string{char(64), char(64), char(64), char(129)};  // 0.5 each
  std::ofstream(long_line, std::ios::binary) << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n" << resolution << "\n" << data;
  const Image wide = read_image(long_line);
  EXPECT_EQ(wide.width, 25u);
  EXPECT_EQ(wide.height, 1u);
  EXPECT_EQ(wide.pixels[24], glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
}

// fuzz_image: an EXR with a 32-bit unsigned channel: read_exr_channels
// asked tinyexr for it as float, which tinyexr 1.0.1 asserts against
// (DecodePixelData: requested_pixel_types[c] == TINYEXR_PIXELTYPE_UINT), and
// Debian's libtinyexr keeps its asserts: vkrt aborted (the CI's "deadly
// signal"). A UINT channel is now requested as UINT and converted to
// float (an integer each).
TEST(FuzzRegressions, ExrUintChannelIsReadWithoutAnAssert) {
  const std::string path = copy_to_temp("image/exr-uint-channel-read-as-float.exr", "uint.exr");
  uint32_t w = 0, h = 0;
  const auto channels = read_exr_channels(path, w, h);
  ASSERT_EQ(channels.size(), 2u);  // "R\xf6\x01" (UINT) and "depth.Z"
  for (const auto& [name, values] : channels) {
    EXPECT_EQ(values.size(), size_t(w) * h) << name;
    for (float v : values) ASSERT_TRUE(std::isfinite(v)) << name;
  }
  const auto uint_channel = channels.find(std::string("R\xf6\x01"));
  ASSERT_NE(uint_channel, channels.end());
  for (float v : uint_channel->second) EXPECT_EQ(v, std::floor(v));
}

// An empty IDAT chunk adds nothing to the image's zlib stream, so a valid
// PNG with empty IDAT chunks before, between and after its data decodes to
// the same pixels as without them, through read_png and as a glTF texture.
TEST(FuzzRegressions, EmptyIdatChunksChangeNoPixel) {
  const std::string plain = test::temp_path("fuzz-regressions/plain.png");
  fs::create_directories(fs::path(plain).parent_path());
  std::vector<uint32_t> rgba8(7 * 5);
  for (size_t i = 0; i < rgba8.size(); ++i) rgba8[i] = uint32_t(i * 2654435761u) | 0xFF000000u;
  write_png_rgba8(plain, 7, 5, rgba8);
  std::ifstream in(plain, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  // An empty IDAT chunk: length 0, "IDAT", the CRC-32 of "IDAT".
  const std::string empty_idat("\0\0\0\0IDAT\x35\xAF\x06\x1E", 12);
  const size_t first_idat = bytes.find("IDAT") - 4, iend = bytes.find("IEND") - 4;
  ASSERT_LT(first_idat, iend);
  const std::string with_empty = bytes.substr(0, first_idat) + empty_idat + empty_idat +
                                 bytes.substr(first_idat, iend - first_idat) + empty_idat + bytes.substr(iend);
  std::vector<uint8_t> storage;
  const std::span<const uint8_t> given =
      stb_bytes(reinterpret_cast<const uint8_t*>(with_empty.data()), with_empty.size(), storage);
  EXPECT_EQ(std::string(given.begin(), given.end()), bytes) << "stb is given the file without its 3 empty IDATs";
  const std::string padded = test::temp_path("fuzz-regressions/empty-idats.png");
  std::ofstream(padded, std::ios::binary) << with_empty;
  const Image a = read_png(plain), b = read_png(padded);
  ASSERT_EQ(b.width, 7u);
  ASSERT_EQ(b.height, 5u);
  for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << "pixel " << i;

  const Scene s = load_gltf_text(textured_gltf(with_empty, "image/png"), "empty-idats.gltf");
  ASSERT_EQ(s.textures.size(), 1u) << ::testing::PrintToString(s.warnings);
  ASSERT_EQ(s.textures[0].rgba8.size(), rgba8.size() * 4);
  for (size_t i = 0; i < rgba8.size(); ++i)
    for (int c = 0; c < 4; ++c)
      ASSERT_EQ(s.textures[0].rgba8[4 * i + size_t(c)], uint8_t(rgba8[i] >> (8 * c))) << "pixel " << i << " channel " << c;
}

}  // namespace
}  // namespace vkrt
