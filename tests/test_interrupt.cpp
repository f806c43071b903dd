// Issue 14, item 4: an interrupted render loses nothing. SIGINT or SIGTERM
// stops `vkrt render` after the current dispatch; it writes the image
// accumulated so far (every pixel a weighted mean of its own samples), says
// how many samples it holds, records them in the JSON, and exits 128 + the
// signal.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

void expect_interrupted_render(const std::string& signal, int exit_code) {
  SCOPED_TRACE("SIG" + signal);
  const std::string image = test::temp_path("interrupted_" + signal + ".pfm");
  const std::string json = test::temp_path("interrupted_" + signal + ".json");
  std::filesystem::remove(image);
  // 64x64 at a million samples per pixel would take hours; the signal comes after 8 s.
  test::RunResult r = test::run_vkrt_signalled(
      signal, 8, "render --width 64 --height 64 --spp 1000000 -o " + image + " --json " + json);
  ASSERT_EQ(r.exit_code, exit_code) << r.output;
  EXPECT_NE(r.output.find("interrupted by SIG" + signal), std::string::npos) << r.output;
  ASSERT_TRUE(std::filesystem::exists(image)) << r.output;
  std::ifstream in(json);
  const nlohmann::json rec = nlohmann::json::parse(in);
  EXPECT_TRUE(rec["interrupted"].get<bool>());
  EXPECT_EQ(rec["spp"], 1000000);
  const uint32_t spp_min = rec["spp_min"], spp_max = rec["spp_max"];
  const uint64_t samples = rec["samples_done"];
  EXPECT_LE(spp_min, spp_max);
  EXPECT_LT(spp_max, 1000000u);
  EXPECT_GE(samples, uint64_t(64 * 64) * spp_min);
  EXPECT_LE(samples, uint64_t(64 * 64) * spp_max);
  EXPECT_GT(samples, 0u) << "at least the dispatch under way when the signal came";
  const Image img = read_image(image);
  ASSERT_EQ(img.width, 64u);
  double sum = 0;
  size_t bad = 0;
  for (const glm::vec4& p : img.pixels) {
    bad += !(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    sum += p.x + p.y + p.z;
  }
  EXPECT_EQ(bad, 0u);
  if (spp_min > 0) EXPECT_GT(sum, 0.0) << "a lit scene whose every pixel has samples";
}

TEST(InterruptedRender, SigintWritesTheImageSoFar) { expect_interrupted_render("INT", 130); }

TEST(InterruptedRender, SigtermWritesTheImageSoFar) { expect_interrupted_render("TERM", 143); }

}  // namespace
}  // namespace vkrt
