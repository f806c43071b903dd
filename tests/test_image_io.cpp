// Image files: PFM and EXR round trips are exact for float, PNG within one
// 8-bit sRGB step; the byte layout of our PFM; the extension dispatch; and
// every reader's errors name the file and the problem.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include <gtest/gtest.h>

#include "check.hpp"
#include "image/image.hpp"
#include "io/output_path.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using test::temp_path;

Image random_image(uint32_t w, uint32_t h, float lo, float hi, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> dist(lo, hi);
  Image image{w, h, std::vector<glm::vec4>(size_t(w) * h)};
  for (glm::vec4& p : image.pixels) p = {dist(rng), dist(rng), dist(rng), std::clamp(dist(rng), 0.0f, 1.0f)};
  return image;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

using test::expect_error;

TEST(ImageFile, PfmRoundTripIsExactForRgb) {
  Image image = random_image(37, 23, -10.0f, 1000.0f, 1);
  image.pixels[5] = {0.0f, -0.0f, 1e-30f, 1.0f};
  image.pixels[6] = {INFINITY, -INFINITY, 3.4e38f, 1.0f};
  std::string path = temp_path("round.pfm");
  write_pfm(path, image);
  Image back = read_pfm(path);
  ASSERT_EQ(back.width, 37u);
  ASSERT_EQ(back.height, 23u);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    EXPECT_EQ(std::memcmp(&back.pixels[i], &image.pixels[i], 3 * sizeof(float)), 0) << "pixel " << i;
    EXPECT_EQ(back.pixels[i].w, 1.0f);
  }
}

TEST(ImageFile, PfmLayoutIsLittleEndianBottomRowFirst) {
  Image image{2, 2, {{1, 2, 3, 1}, {4, 5, 6, 1}, {7, 8, 9, 1}, {10, 11, 12, 1}}};  // top row: 1..6
  std::string path = temp_path("layout.pfm");
  write_pfm(path, image);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string header = "PF\n2 2\n-1\n";
  ASSERT_EQ(bytes.size(), header.size() + 12 * sizeof(float));
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  float values[12];
  std::memcpy(values, bytes.data() + header.size(), sizeof(values));
  const float expected[12] = {7, 8, 9, 10, 11, 12, 1, 2, 3, 4, 5, 6};  // bottom row first
  for (int i = 0; i < 12; ++i) EXPECT_EQ(values[i], expected[i]) << i;
}

TEST(ImageFile, PfmReadsBigEndianAndGrey) {
  auto be = [](float v) {
    uint32_t u;
    std::memcpy(&u, &v, 4);
    u = __builtin_bswap32(u);
    return std::string(reinterpret_cast<const char*>(&u), 4);
  };
  std::string path = temp_path("be.pfm");
  write_bytes(path, "Pf\n1 2\n1.0\n" + be(0.25f) + be(-2.0f));  // grey, big-endian: bottom 0.25, top -2
  Image image = read_pfm(path);
  ASSERT_EQ(image.width, 1u);
  ASSERT_EQ(image.height, 2u);
  EXPECT_EQ(image.pixels[0], glm::vec4(-2.0f, -2.0f, -2.0f, 1.0f));
  EXPECT_EQ(image.pixels[1], glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
}

TEST(ImageFile, ExrRoundTripIsExactForRgba) {
  for (auto [w, h] : {std::pair{5u, 3u}, std::pair{40u, 33u}}) {  // tinyexr: uncompressed below 16x16, ZIP above
    Image image = random_image(w, h, -5.0f, 500.0f, w);
    std::string path = temp_path("round.exr");
    write_exr(path, image);
    Image back = read_exr(path);
    ASSERT_EQ(back.width, w);
    ASSERT_EQ(back.height, h);
    for (size_t i = 0; i < image.pixels.size(); ++i) ASSERT_EQ(back.pixels[i], image.pixels[i]) << w << "x" << h << " pixel " << i;
  }
}

TEST(ImageFile, PngRoundTripIsWithinOneSrgbStep) {
  Image image = random_image(37, 23, 0.0f, 1.0f, 3);
  image.pixels[0] = {0.0f, 1.0f, 0.0031308f, 0.0f};
  std::string path = temp_path("round.png");
  write_png(path, image);
  Image back = read_png(path);
  ASSERT_EQ(back.width, 37u);
  ASSERT_EQ(back.height, 23u);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(linear_to_srgb(back.pixels[i][c]), linear_to_srgb(image.pixels[i][c]), 1.0f / 255.0f) << i << "." << c;
    EXPECT_NEAR(back.pixels[i].w, image.pixels[i].w, 1.0f / 255.0f) << i;
  }
  // The codes themselves survive exactly: decoding and re-encoding is the identity.
  for (int code = 0; code < 256; ++code) EXPECT_EQ(linear_to_srgb8(srgb_to_linear(code / 255.0f)), code);
}

TEST(ImageFile, ExtensionChoosesTheFormat) {
  Image image = random_image(8, 4, 0.0f, 1.0f, 4);
  for (std::string name : {"a.pfm", "b.EXR", "c.png"}) {
    std::string path = temp_path(name);
    write_image(path, image);
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    if (name == "a.pfm") EXPECT_EQ(std::string(magic, 2), "PF");
    if (name == "b.EXR") EXPECT_EQ(uint8_t(magic[0]), 0x76);  // OpenEXR magic 76 2f 31 01
    if (name == "c.png") EXPECT_EQ(std::string(magic + 1, 3), "PNG");
    Image back = read_image(path);
    EXPECT_EQ(back.width, 8u);
    EXPECT_EQ(back.height, 4u);
  }
  std::string jpg = temp_path("d.jpg");
  expect_error([&] { write_image(jpg, image); }, {jpg, "'.jpg'", ".png, .exr, .pfm"});
  expect_error([&] { read_image(jpg); }, {jpg, ".png, .exr, .pfm"});
  expect_error([&] { read_image(temp_path("noextension")); }, {"noextension", "unsupported"});
}

TEST(ImageFile, ReadErrorsNameTheFileAndTheProblem) {
  for (std::string name : {"missing.png", "missing.pfm", "missing.exr"}) {
    std::string path = temp_path(name);
    expect_error([&] { read_image(path); }, {path, "no such file"});
  }
  std::string pfm = temp_path("bad.pfm");
  write_bytes(pfm, "P6\n2 2\n255\n");
  expect_error([&] { read_pfm(pfm); }, {pfm, "not a PFM"});
  write_bytes(pfm, "PF\n0 2\n-1\n");
  expect_error([&] { read_pfm(pfm); }, {pfm, "bad PFM header"});
  write_bytes(pfm, "PF\n2 2\nabc\n");
  expect_error([&] { read_pfm(pfm); }, {pfm, "scale"});
  write_bytes(pfm, "PF\n2 2\n-1\n" + std::string(47, '\0'));  // one byte short of 48
  expect_error([&] { read_pfm(pfm); }, {pfm, "truncated", "48 bytes", "has 47"});

  std::string exr = temp_path("bad.exr");
  write_bytes(exr, "not an exr file at all");
  expect_error([&] { read_exr(exr); }, {exr, "cannot read EXR"});
  std::string png = temp_path("bad.png");
  write_bytes(png, "\x89PNG\r\n\x1a\n truncated");
  expect_error([&] { read_png(png); }, {png, "cannot read PNG"});
}

TEST(ImageFile, WriteErrorsNameTheFile) {
  Image image = random_image(2, 2, 0.0f, 1.0f, 5);
  for (std::string ext : {".png", ".pfm", ".exr"}) {
    std::string path = "/nonexistent-dir/x" + ext;
    expect_error([&] { write_image(path, image); }, {path});
  }
}

// The 8-bit sRGB encoding rounds the exact transfer function: threshold k
// is the first float that encodes to k + 1, the float below it to k (the
// exact function in double, as a second implementation of IEC 61966-2-1).
TEST(ImageFile, Srgb8ThresholdsRoundTheExactTransferFunction) {
  auto exact_code = [](float x) {
    double c = std::clamp(double(x), 0.0, 1.0);
    double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    return int(std::floor(s * 255.0 + 0.5));
  };
  const auto& t = srgb8_thresholds();
  for (int k = 0; k < 255; ++k) {
    EXPECT_EQ(linear_to_srgb8(t[size_t(k)]), k + 1) << k;
    EXPECT_EQ(linear_to_srgb8(std::nextafter(t[size_t(k)], 0.0f)), k) << k;
    EXPECT_EQ(exact_code(t[size_t(k)]), k + 1) << k;
    EXPECT_EQ(exact_code(std::nextafter(t[size_t(k)], 0.0f)), k) << k;
    if (k > 0) EXPECT_LT(t[size_t(k) - 1], t[size_t(k)]);
  }
  EXPECT_EQ(linear_to_srgb8(0.0f), 0);
  EXPECT_EQ(linear_to_srgb8(-1.0f), 0);
  EXPECT_EQ(linear_to_srgb8(std::nanf("")), 0);
  EXPECT_EQ(linear_to_srgb8(1.0f), 255);
  EXPECT_EQ(linear_to_srgb8(1e30f), 255);
  for (int i = 0; i <= 1000; ++i) EXPECT_EQ(linear_to_srgb8(i / 1000.0f), exact_code(i / 1000.0f)) << i;
}

}  // namespace
}  // namespace vkrt

namespace vkrt {
namespace {

// Files are written atomically: a failed write leaves neither a partial file
// under the final name nor the temporary; an old file survives a failed
// overwrite; a successful write leaves only the file.
TEST(AtomicWrite, NoPartialFileUnderTheFinalName) {
  const std::string dir = test::temp_path("atomic");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/out.bin";
  EXPECT_THROW(write_atomically(path,
                                [](const std::string& temporary) {
                                  std::ofstream(temporary) << "half";
                                  throw Error("the disk is full");
                                }),
               Error);
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "neither the file nor the temporary";
  std::ofstream(path) << "old";
  EXPECT_THROW(write_atomically(path, [](const std::string&) { throw Error("failed"); }), Error);
  std::ifstream old(path);
  std::string kept;
  old >> kept;
  EXPECT_EQ(kept, "old");
  Image img;
  img.width = 3;
  img.height = 2;
  img.pixels.assign(6, glm::vec4(0.25f, 0.5f, 1.0f, 1.0f));
  for (const char* name : {"a.png", "a.exr", "a.pfm"}) {
    write_image(dir + "/" + name, img);
    EXPECT_EQ(read_image(dir + "/" + name).width, 3u) << name;
  }
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 4u);
  // Into a folder that cannot be written: an error, and nothing there.
  if (::geteuid() != 0) {  // root writes anywhere
    std::filesystem::create_directories(dir + "/ro");
    std::filesystem::permissions(dir + "/ro", std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    EXPECT_THROW(write_image(dir + "/ro/x.png", img), Error);
    EXPECT_TRUE(std::filesystem::is_empty(dir + "/ro"));
  }
  // /dev/full fails every write: the PFM writer reports it and leaves nothing.
  EXPECT_THROW(write_atomically(dir + "/full.pfm",
                                [](const std::string&) {
                                  std::ofstream out("/dev/full", std::ios::binary);
                                  out << std::string(1 << 16, 'x');
                                  out.close();
                                  if (!out) throw Error("no space left on device");
                                }),
               Error);
  EXPECT_FALSE(std::filesystem::exists(dir + "/full.pfm"));
}

}  // namespace
}  // namespace vkrt
