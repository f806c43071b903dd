// vkrt view, run as a separate process in a window (under xvfb-run when
// there is no display; skipped with the reason when neither works), with
// the validation layers on: any validation message makes it exit 3. Its
// screenshots are compared with `vkrt render` of the same camera, samples
// and size, pixel for pixel; its per-frame JSON tells what each frame did.
#include <algorithm>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

#define REQUIRE_DISPLAY()                                                                   \
  do {                                                                                      \
    if (!test::display_runner().available) GTEST_SKIP() << test::display_runner().why;      \
  } while (0)

nlohmann::json read_json(const std::string& path) {
  std::ifstream f(path);
  EXPECT_TRUE(f.good()) << path;
  return nlohmann::json::parse(f);
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}

// Both PNGs exist, have the same size and the same pixels.
void expect_same_png(const std::string& a, const std::string& b) {
  Image x = read_png(a), y = read_png(b);
  ASSERT_EQ(x.width, y.width);
  ASSERT_EQ(x.height, y.height);
  size_t differ = 0;
  for (size_t i = 0; i < x.pixels.size(); ++i) differ += x.pixels[i] != y.pixels[i];
  EXPECT_EQ(differ, 0u) << a << " and " << b << " differ in " << differ << " of " << x.pixels.size() << " pixels";
}

std::string duck() { return test::shared_scenes_dir() + "/khronos-Duck/Duck.glb"; }

// N frames of M samples each are the headless render of N x M samples: the
// same sample indices added in the same order, the same display pass.
TEST(Viewer, ScreenshotEqualsTheHeadlessRenderWithFixedSamplesPerFrame) {
  REQUIRE_DISPLAY();
  std::string shot = test::temp_path("view-fixed.png"), ref = test::temp_path("render-fixed.png");
  auto v = test::run_vkrt_windowed("view --size 96x72 --frames 4 --spp-per-frame 4 --spp 16 --sampler stratified "
                                   "--screenshot " + shot);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("16 spp"), std::string::npos) << v.output;
  auto r = test::run_vkrt("render --width 96 --height 72 --spp 16 --sampler stratified --quiet -o " + ref);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_png(shot, ref);
}

// The frame-time budget decides how many samples each frame renders (and
// the first frame is a preview); once the target is reached the result is
// the same as above. A textured scene with normals.
TEST(Viewer, ScreenshotEqualsTheHeadlessRenderWithTheFrameBudget) {
  REQUIRE_DISPLAY();
  if (!test::shared_scenes_present()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  std::string shot = test::temp_path("view-auto.png"), ref = test::temp_path("render-auto.png");
  std::string json = test::temp_path("view-auto.json");
  auto v = test::run_vkrt_windowed("view " + duck() + " --size 80x60 --frames 40 --spp 8 --frame-ms 10 --screenshot " +
                                   shot + " --json " + json);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  nlohmann::json j = read_json(json);
  EXPECT_EQ(j["frames"].back()["spp"], 8) << "the target should be reached in 40 frames";
  EXPECT_TRUE(j["frames"][0]["moving"]) << "the first frame of the budgeted mode is a preview";
  auto r = test::run_vkrt("render " + duck() + " --width 80 --height 60 --spp 8 --quiet -o " + ref);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_png(shot, ref);
}

// Resizing, minimising, switching the builder, loading a bad file and then
// a good one, in one scripted session: no validation message, no crash;
// accumulation restarts where what is rendered changed (resize, builder,
// new scene) and goes on where it did not (minimise, failed load); the
// final image is the headless render of the final state.
TEST(Viewer, ScriptedSessionSurvivesResizeMinimiseBuilderSwitchAndABadFile) {
  REQUIRE_DISPLAY();
  std::string bad = test::temp_path("bad.gltf");
  write_text(bad, "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"byteLength\": 48, \"uri\": \"missing.bin\"}]}");
  std::string good = test::source_dir() + "/scenes/cornell_box.gltf";
  std::string script = test::temp_path("session.txt");
  write_text(script, "3 resize 120 80\n"
                     "8 builder sah-binned\n"
                     "12 minimise\n"
                     "15 restore\n"
                     "18 load " + bad + "\n"
                     "22 load " + good + "\n");
  std::string json = test::temp_path("session.json"), shot = test::temp_path("session.png");
  auto v = test::run_vkrt_windowed("view --size 160x100 --frames 70 --spp 6 --spp-per-frame 1 --script " + script +
                                   " --json " + json + " --screenshot " + shot);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find(bad), std::string::npos) << "the bad file's error names it:\n" << v.output;
  nlohmann::json j = read_json(json);
  const auto& frames = j["frames"];
  ASSERT_EQ(frames.size(), 70u);
  auto frame = [&](int i) { return frames[size_t(i)]; };
  EXPECT_EQ(frame(2)["width"], 160);
  EXPECT_EQ(frame(2)["spp"], 3);
  // Resize: the new size, accumulation from the start.
  EXPECT_EQ(frame(4)["width"], 120);
  EXPECT_EQ(frame(4)["height"], 80);
  EXPECT_LE(frame(4)["spp"].get<int>(), 2);
  // Builder switch: the event, and a restart.
  bool switched = false;
  for (const auto& e : j["events"]) switched |= e["event"] == "builder" && e["builder"] == "sah-binned";
  EXPECT_TRUE(switched) << j["events"].dump();
  // Minimised: nothing rendered from frame 12 to 14, accumulation kept.
  for (int i = 12; i < 15; ++i) EXPECT_FALSE(frame(i)["rendered"]) << i;
  EXPECT_TRUE(frame(15)["rendered"]);
  EXPECT_EQ(frame(15)["spp"], frame(11)["spp"].get<int>() + 1);
  // The bad file fails and changes nothing; the good one restarts.
  bool failed = false, loaded = false;
  for (const auto& e : j["events"]) {
    if (e["event"] == "load-failed") failed = e["error"].get<std::string>().find(bad) != std::string::npos;
    if (e["event"] == "load") loaded = e["scene"] == good;
  }
  EXPECT_TRUE(failed) << j["events"].dump();
  EXPECT_TRUE(loaded) << j["events"].dump();
  EXPECT_EQ(frames.back()["spp"], 6);
  std::string ref = test::temp_path("session-ref.png");
  auto r = test::run_vkrt("render " + good + " --width 120 --height 80 --spp 6 --builder sah-binned --quiet -o " + ref);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_png(shot, ref);
}

// Every view mode, sampler and filter, the controls and keys, with the
// validation layers watching; the inspection views look different from the
// shaded image.
TEST(Viewer, EveryViewModeAndControlRunsCleanly) {
  REQUIRE_DISPLAY();
  std::string script = test::temp_path("controls.txt"), shaded = test::temp_path("c-shaded.png");
  std::string heat = test::temp_path("c-heat.png");
  write_text(script, "3 screenshot " + shaded + "\n"
                     "3 view base-colour\n4 view normals\n5 view primitive\n6 view depth\n7 view heat-triangles\n"
                     "8 view bvh-depth\n9 view heat-nodes\n12 screenshot " + heat + "\n"
                     "12 view shaded\n13 sampler random\n14 sampler r2\n15 filter tent\n16 shadows off\n"
                     "17 ao 2\n18 ao-distance 0.5\n19 exposure 1.5\n20 spp-per-frame auto\n21 key h\n22 key h\n"
                     "23 orbit 0.4 0.2\n24 zoom 2\n25 pan 0.1 0.1\n26 key f\n27 key r\n28 builder median-spatial\n"
                     "30 key p\n");
  auto v = test::run_vkrt_windowed("view --size 64x48 --frames 34 --spp-per-frame 1 --script " + script);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  Image a = read_png(shaded), b = read_png(heat);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  size_t differ = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) differ += a.pixels[i] != b.pixels[i];
  EXPECT_GT(differ, a.pixels.size() / 2) << "the heat view should not look like the shaded one";
}

// The window shows the display image 1:1 (a still camera at the full size)
// under the overlay; H hides the overlay: the window is then the image.
TEST(Viewer, WindowShowsTheImageUnderTheOverlayAndHHidesIt) {
  REQUIRE_DISPLAY();
  std::string script = test::temp_path("window.txt"), with = test::temp_path("w-overlay.png");
  std::string without = test::temp_path("w-plain.png"), image = test::temp_path("w-image.png");
  write_text(script, "4 window-screenshot " + with + "\n5 key h\n6 window-screenshot " + without + "\n");
  auto v = test::run_vkrt_windowed("view --size 400x300 --frames 7 --spp 4 --spp-per-frame 1 --script " + script +
                                   " --screenshot " + image);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  expect_same_png(without, image);
  Image a = read_png(with), b = read_png(image);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  size_t differ_panel = 0, differ_elsewhere = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) {
      bool differ = a.at(x, y) != b.at(x, y);
      (x < 40 && y < 40 ? differ_panel : differ_elsewhere) += differ;
    }
  EXPECT_GT(differ_panel, 800u) << "the overlay's panel should cover the top-left corner";
  EXPECT_LT(differ_elsewhere, a.pixels.size()) << "and not the whole window";
}

// A camera path moves the camera every frame: every frame after the first
// renders the moving camera's preview, and the summary says so.
TEST(Viewer, CameraPathRendersPreviewsAndSummarisesThem) {
  REQUIRE_DISPLAY();
  std::string json = test::temp_path("orbit.json");
  auto v = test::run_vkrt_windowed("view --size 128x96 --frames 16 --warmup 2 --camera-path orbit --json " + json);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  nlohmann::json j = read_json(json);
  for (size_t i = 1; i < j["frames"].size(); ++i) EXPECT_TRUE(j["frames"][i]["moving"]) << i;
  EXPECT_EQ(j["summary"]["moving"]["frames"], 14);
  EXPECT_GT(j["summary"]["moving"]["fps_median"].get<double>(), 0.0);
  EXPECT_GT(j["first_image_ms"].get<double>(), 0.0);
  double shares = 0;
  for (auto& [name, share] : j["summary"]["all"]["share"].items()) shares += share.get<double>();
  EXPECT_NEAR(shares, 1.0, 1e-6);
}

// Without a display: one line that says so, exit code 5, no crash.
TEST(Viewer, NoDisplayIsOneLineAndExitCode5) {
  auto r = test::run_vkrt_with_env("-u DISPLAY -u WAYLAND_DISPLAY", "view --frames 1");
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

TEST(Viewer, BadOptionsAreRefusedBeforeAWindowOpens) {
  for (const char* args : {"view --present sometimes", "view --size 0x10", "view --screenshot x.exr",
                           "view --spp-per-frame many", "view --script /nonexistent/script.txt --frames 1",
                           "view a.glb b.glb"}) {
    auto r = test::run_vkrt_windowed(args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.output.find("error"), std::string::npos) << args << ": " << r.output;
  }
}

}  // namespace
}  // namespace vkrt
