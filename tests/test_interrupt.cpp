// Issue 14, item 4: an interrupted render loses nothing. SIGINT or SIGTERM
// stops `vkrt render` after the current dispatch; it writes the image
// accumulated so far (every pixel a weighted mean of its own samples), says
// how many samples it holds, records them in the JSON, and exits 128 + the
// signal.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

// Issue 22, item 7: --time-limit stops the render after the pass that
// crosses the limit and writes the whole image with the samples it has
// (exit 0); a render under its limit is untouched.
TEST(TimeLimit, StopsAfterThePassThatCrossesIt) {
  const std::string image = test::temp_path("time_limit.pfm");
  const std::string json = test::temp_path("time_limit.json");
  std::filesystem::remove(image);
  // About a million samples per pixel: hours without the limit.
  test::RunResult r = test::run_vkrt("render --size 64x64 --spp 1000000 --time-limit 2 -o " + image + " --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(image + ": stopped by --time-limit after "), std::string::npos) << r.output;
  ASSERT_TRUE(std::filesystem::exists(image)) << r.output;
  std::ifstream in(json);
  const nlohmann::json rec = nlohmann::json::parse(in);
  EXPECT_TRUE(rec["interrupted"].get<bool>());
  EXPECT_EQ(rec["stopped"], "time-limit");
  EXPECT_GE(rec["render_ms"].get<double>(), 2000.0) << "not before the limit";
  const uint32_t spp_min = rec["spp_min"], spp_max = rec["spp_max"];
  EXPECT_LE(spp_min, spp_max);
  EXPECT_GT(spp_min, 0u) << "every pixel has samples";
  EXPECT_LT(spp_max, 1000000u);
  const Image img = read_image(image);
  size_t bad = 0;
  for (const glm::vec4& p : img.pixels) bad += !(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  EXPECT_EQ(bad, 0u);

  r = test::run_vkrt("render --size 16 --spp 4 --time-limit 600 -o " + image + " --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream again(json);
  const nlohmann::json whole = nlohmann::json::parse(again);
  EXPECT_FALSE(whole["interrupted"].get<bool>());
  EXPECT_EQ(whole["stopped"], "");
  EXPECT_EQ(whole["spp_min"], 4);
  EXPECT_NE(test::run_vkrt("render --time-limit 0 -o " + image).output.find("option --time-limit must be a number in"),
            std::string::npos);
}

// Progress without a terminal: a line whenever another 5% is done (or 10 s
// passed), each with the share done, and the last at 100%.
TEST(TimeLimit, ProgressWithoutATerminalEveryFivePercent) {
  const std::string image = test::temp_path("progress.png");
  // 1024 paths per wave over 96x96 x 64 spp: 576 passes.
  test::RunResult r = test::run_vkrt("render --size 96x96 --spp 64 --paths 1024 -o " + image);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<double> shares;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    const size_t bar = line.find("vkrt: [");
    if (bar == std::string::npos) continue;
    shares.push_back(std::stod(line.substr(line.find(']', bar) + 1)));
    EXPECT_NE(line.find(" s left, "), std::string::npos) << line;
  }
  ASSERT_GE(shares.size(), 20u) << r.output;
  EXPECT_LE(shares.size(), 21u + 2u) << r.output;  // one per 5% step (and the 10 s lines of a slow machine)
  EXPECT_EQ(shares.back(), 100.0);
  for (size_t i = 1; i < shares.size(); ++i) {
    EXPECT_GE(shares[i], shares[i - 1]);
    EXPECT_LE(shares[i] - shares[i - 1], 5.0 + 0.2) << "a line at least every 5% (one pass is 0.17%)";
  }
}

}  // namespace
}  // namespace vkrt
