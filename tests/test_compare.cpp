// `vkrt compare` run as a separate process: the printed line, every JSON
// field, the stored flip-evaluator values, and errors naming the files.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image_error.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using test::RunResult;
using test::temp_path;

RunResult run_compare(const std::string& args) { return test::run_vkrt("compare " + args); }

const std::string kData = std::string(VKRT_SOURCE_DIR) + "/tests/data/flip";

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(Compare, IdenticalImagesGiveZero) {
  std::string a = kData + "/noise_low_ref.png", json = temp_path("same.json");
  RunResult r = run_compare(a + " " + a + " --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("64x64  rmse 0  psnr inf dB  flip 0.000000"), std::string::npos) << r.output;
  nlohmann::json j = read_json(json);
  EXPECT_EQ(j["rmse"], 0.0);
  EXPECT_TRUE(j["psnr"].is_null());
  EXPECT_EQ(j["flip"], 0.0);
}

TEST(Compare, StoredPairGivesTheReferenceValues) {
  const double reference_flip = read_json(kData + "/reference.json")["mean_flip"]["shaded_noise"];
  std::string a = kData + "/shaded_noise_ref.png", b = kData + "/shaded_noise_test.png", json = temp_path("pair.json");
  RunResult r = run_compare(a + " " + b + " --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json j = read_json(json);
  EXPECT_EQ(j["a"], a);
  EXPECT_EQ(j["b"], b);
  EXPECT_EQ(j["width"], 80);
  EXPECT_EQ(j["height"], 64);
  EXPECT_NEAR(j["ppd"].get<double>(), 67.0206, 1e-3);
  EXPECT_NEAR(j["flip"].get<double>(), reference_flip, 1e-3);
  // RMSE and PSNR of the linear values, as the library computes them.
  double expected_rmse = rmse(read_image(a), read_image(b));
  EXPECT_GT(expected_rmse, 0.01);
  EXPECT_DOUBLE_EQ(j["rmse"].get<double>(), expected_rmse);
  EXPECT_NEAR(j["psnr"].get<double>(), 10.0 * std::log10(1.0 / (expected_rmse * expected_rmse)), 1e-9);
  char line[128];
  std::snprintf(line, sizeof(line), "rmse %.6g  psnr %.2f dB  flip %.6f", j["rmse"].get<double>(),
                j["psnr"].get<double>(), j["flip"].get<double>());
  EXPECT_NE(r.output.find(line), std::string::npos) << r.output << "\nexpected: " << line;
}

TEST(Compare, FormatsMix) {
  // The same linear values as PNG, EXR and PFM compare as identical.
  std::string png = kData + "/odd_37x23_ref.png", exr = temp_path("odd.exr"), pfm = temp_path("odd.pfm");
  Image image = read_image(png);
  write_image(exr, image);
  write_image(pfm, image);
  for (const std::string& other : {exr, pfm}) {
    std::string json = temp_path("mix.json");
    RunResult r = run_compare(png + " " + other + " --json " + json);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(read_json(json)["rmse"], 0.0) << other;
    EXPECT_EQ(read_json(json)["flip"], 0.0) << other;
  }
}

TEST(Compare, ErrorsNameTheFiles) {
  std::string a = kData + "/noise_low_ref.png", missing = temp_path("missing.png");
  RunResult r = run_compare(a + " " + missing);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("vkrt compare: error: " + missing + ": no such file"), std::string::npos) << r.output;

  std::string small = kData + "/odd_37x23_ref.png";
  r = run_compare(a + " " + small);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(a + " is 64x64, " + small + " is 37x23"), std::string::npos) << r.output;

  r = run_compare(a + " " + temp_path("x.tga"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("supported: .png, .exr, .pfm"), std::string::npos) << r.output;

  r = run_compare(a);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("compare needs two images"), std::string::npos) << r.output;

  r = run_compare(a + " " + a + " --bogus");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("unknown option --bogus"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace vkrt
