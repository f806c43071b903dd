// FLIP (host/image/flip.cpp) against NVIDIA's reference implementation:
// tests/data/flip holds image pairs and flip-evaluator's mean FLIP for each
// (tools/flip-validate writes them); ours must agree within 1e-3 per pair.
// Then properties: zero for identical images, values in [0, 1], inputs
// clamped; and RMSE/PSNR (host/image/image_error.hpp) by hand.
#include <cmath>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "check.hpp"
#include "image/flip.hpp"
#include "image/image_error.hpp"

namespace vkrt {
namespace {

const std::string kData = std::string(VKRT_SOURCE_DIR) + "/tests/data/flip";

nlohmann::json reference_values() {
  std::ifstream in(kData + "/reference.json");
  if (!in) throw Error(kData + "/reference.json: cannot open");
  return nlohmann::json::parse(in);
}

Image random_image(uint32_t w, uint32_t h, float lo, float hi, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> dist(lo, hi);
  Image image{w, h, std::vector<glm::vec4>(size_t(w) * h)};
  for (glm::vec4& p : image.pixels) p = {dist(rng), dist(rng), dist(rng), 1.0f};
  return image;
}

Image constant_image(uint32_t w, uint32_t h, glm::vec4 colour) {
  return Image{w, h, std::vector<glm::vec4>(size_t(w) * h, colour)};
}

TEST(Flip, MatchesReferenceImplementationPerPair) {
  nlohmann::json ref = reference_values();
  ASSERT_EQ(ref["mode"], "LDR");
  const auto& values = ref["mean_flip"];
  ASSERT_GE(values.size(), 8u);
  double worst = 0;
  for (const auto& [name, expected] : values.items()) {
    Image a = read_image(kData + "/" + name + "_ref.png");
    Image b = read_image(kData + "/" + name + "_test.png");
    double ours = mean_flip(a, b);
    EXPECT_NEAR(ours, expected.get<double>(), 1e-3) << name << " (" << a.width << "x" << a.height << ")";
    worst = std::max(worst, std::abs(ours - expected.get<double>()));
  }
  std::printf("max |ours - flip-evaluator %s| = %.3g over %zu pairs\n",
              ref["flip_evaluator_version"].get<std::string>().c_str(), worst, values.size());
}

TEST(Flip, DefaultPixelsPerDegree) {
  EXPECT_NEAR(FlipOptions{}.ppd, 67.0206, 1e-3);  // 0.7 m, 0.7 m wide, 3840 pixels
  EXPECT_NEAR(flip_pixels_per_degree(1.0f, 1000.0f, 0.5f), 2000.0 * M_PI / 180.0, 1e-3);
}

TEST(Flip, IdenticalImagesGiveZero) {
  for (auto [w, h] : {std::pair{1u, 1u}, std::pair{5u, 3u}, std::pair{37u, 23u}, std::pair{64u, 64u}}) {
    Image a = random_image(w, h, 0.0f, 1.0f, w * 100 + h);
    std::vector<float> map = flip_error_map(a, a);
    for (size_t i = 0; i < map.size(); ++i) ASSERT_EQ(map[i], 0.0f) << w << "x" << h << " pixel " << i;
    EXPECT_EQ(mean_flip(a, a), 0.0);
  }
  Image shaded = read_image(kData + "/shaded_noise_ref.png");
  EXPECT_EQ(mean_flip(shaded, shaded), 0.0);
}

TEST(Flip, ValuesLieInTheUnitInterval) {
  std::vector<std::pair<Image, Image>> pairs = {
      {random_image(37, 23, 0.0f, 1.0f, 1), random_image(37, 23, 0.0f, 1.0f, 2)},
      {constant_image(16, 16, glm::vec4(0.0f)), constant_image(16, 16, glm::vec4(1.0f))},
      {constant_image(9, 7, {0, 1, 0, 1}), constant_image(9, 7, {0, 0, 1, 1})},  // green vs blue: cmax
      {random_image(20, 20, -5.0f, 5.0f, 3), random_image(20, 20, -5.0f, 5.0f, 4)},
  };
  for (size_t p = 0; p < pairs.size(); ++p) {
    std::vector<float> map = flip_error_map(pairs[p].first, pairs[p].second);
    for (size_t i = 0; i < map.size(); ++i) {
      ASSERT_GE(map[i], 0.0f) << "pair " << p << " pixel " << i;
      ASSERT_LE(map[i], 1.0f) << "pair " << p << " pixel " << i;
    }
  }
  // Flat green against flat blue is the largest colour difference: 1 (no features).
  EXPECT_NEAR(mean_flip(pairs[2].first, pairs[2].second), 1.0, 1e-5);
}

TEST(Flip, LinearInputIsClampedToTheUnitInterval) {
  Image a = random_image(24, 17, -1.0f, 3.0f, 5), b = random_image(24, 17, -1.0f, 3.0f, 6);
  Image ca = a, cb = b;
  for (Image* image : {&ca, &cb})
    for (glm::vec4& p : image->pixels) p = glm::clamp(p, 0.0f, 1.0f);
  EXPECT_EQ(mean_flip(a, b), mean_flip(ca, cb));
  // NaN counts as 0, +inf as 1.
  Image n = constant_image(4, 4, glm::vec4(NAN, INFINITY, 0.5f, 1.0f));
  Image c = constant_image(4, 4, {0.0f, 1.0f, 0.5f, 1.0f});
  EXPECT_EQ(mean_flip(n, c), 0.0);
}

TEST(Flip, SizeMismatchAndEmptyImagesAreErrors) {
  EXPECT_THROW(mean_flip(random_image(4, 5, 0, 1, 1), random_image(5, 4, 0, 1, 1)), Error);
  EXPECT_THROW(mean_flip(Image{}, Image{}), Error);
}

TEST(ImageError, IdenticalImages) {
  Image a = random_image(13, 7, -1.0f, 2.0f, 7);
  ImageError e = compare_images(a, a);
  EXPECT_EQ(e.rmse, 0.0);
  EXPECT_TRUE(std::isinf(e.psnr) && e.psnr > 0);
  EXPECT_EQ(e.flip, 0.0);
}

TEST(ImageError, RmseAndPsnrByHand) {
  Image a = constant_image(10, 10, {0.0f, 0.5f, 2.0f, 1.0f});
  Image b = constant_image(10, 10, {0.1f, 0.5f, 2.0f, 0.0f});  // alpha is ignored, values are not clamped
  b.pixels[0].z = 3.0f;  // one channel of one pixel off by 1
  // mse = (100 * 0.01 + 1) / 300
  double mse = (100 * double(0.1f) * double(0.1f) + 1.0) / 300.0;
  ImageError e = compare_images(a, b);
  EXPECT_NEAR(e.rmse, std::sqrt(mse), 1e-9);
  EXPECT_NEAR(e.psnr, 10.0 * std::log10(1.0 / mse), 1e-9);
  EXPECT_NEAR(psnr_from_rmse(0.1), 20.0, 1e-12);
}

TEST(ImageError, SizeMismatchNamesBothSizes) {
  try {
    compare_images(random_image(37, 23, 0, 1, 1), random_image(23, 37, 0, 1, 1));
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("37x23 and 23x37"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vkrt
