// vkrt view, run as a separate process in a window (under xvfb-run when
// there is no display; skipped with the reason when neither works), with
// the validation layers on: any validation message makes it exit 3. Its
// screenshots are compared with `vkrt render` of the same camera, samples
// and size, pixel for pixel; its per-frame JSON tells what each frame did.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.hpp"
#include "deforming_doc.hpp"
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

// The camera flags work in the viewer as in vkrt render: the same image,
// and automatic framing for the window's (non-square) size.
TEST(Viewer, CameraFlagsGiveTheHeadlessRendersCamera) {
  REQUIRE_DISPLAY();
  for (std::string flags : {std::string(""), std::string(" --eye 20,-60,80 --look-at 50,50,0 --up 0,0,1 --fov 50")}) {
    SCOPED_TRACE(flags);
    std::string shot = test::temp_path("view-cam.png"), ref = test::temp_path("render-cam.png");
    auto v = test::run_vkrt_windowed("view procedural:terrain:2000 --size 64x40 --frames 2 --spp-per-frame 2 --spp 4 "
                                     "--screenshot " + shot + flags);
    ASSERT_EQ(v.exit_code, 0) << v.output;
    auto r = test::run_vkrt("render procedural:terrain:2000 --width 64 --height 40 --spp 4 --quiet -o " + ref + flags);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    expect_same_png(shot, ref);
  }
}

// --layout: the viewer traces the wide BVHs (the GPU encoder's, for the
// LBVH) and shows vkrt render's image of the binary layout, pixel for pixel.
TEST(Viewer, WideLayoutsShowTheBinaryLayoutsImage) {
  REQUIRE_DISPLAY();
  std::string ref = test::temp_path("render-layout.png");
  auto r = test::run_vkrt("render procedural:terrain:2000 --width 64 --height 40 --spp 4 --quiet -o " + ref);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* layout : {"bvh4", "bvh8"}) {
    SCOPED_TRACE(layout);
    std::string shot = test::temp_path(std::string("view-") + layout + ".png");
    std::string json = test::temp_path(std::string("view-") + layout + ".json");
    auto v = test::run_vkrt_windowed("view procedural:terrain:2000 --size 64x40 --frames 2 --spp-per-frame 2 --spp 4 "
                                     "--layout " + std::string(layout) + " --screenshot " + shot + " --json " + json);
    ASSERT_EQ(v.exit_code, 0) << v.output;
    expect_same_png(shot, ref);
    nlohmann::json j = read_json(json);
    EXPECT_EQ(j["layout"], layout);
    EXPECT_LT(j["bvh_nodes"].get<uint32_t>(), 1999u * 6 / 10) << "a wide BVH has far fewer nodes than the binary 1999";
  }
}

// An instanced scene in two levels (the forest: one tree, three
// instances, one mirrored): the viewer shows vkrt render's two-level image
// pixel for pixel, and its JSON and overlay say two levels.
TEST(Viewer, InstancedScenesShowTheHeadlessTwoLevelRender) {
  REQUIRE_DISPLAY();
  std::string shot = test::temp_path("view-forest.png"), ref = test::temp_path("render-forest.png");
  std::string json = test::temp_path("view-forest.json");
  auto v = test::run_vkrt_windowed("view procedural:forest:3 --size 64x40 --frames 2 --spp-per-frame 2 --spp 4 "
                                   "--screenshot " + shot + " --json " + json);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("two levels: 1 distinct meshes, 3 instances"), std::string::npos) << v.output;
  auto r = test::run_vkrt("render procedural:forest:3 --width 64 --height 40 --spp 4 --quiet -o " + ref);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_png(shot, ref);
  nlohmann::json j = read_json(json);
  EXPECT_EQ(j["triangles"].get<uint64_t>(), 3u * 98240u);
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
                     "24 load " + good + "\n");
  std::string json = test::temp_path("session.json"), shot = test::temp_path("session.png");
  auto v = test::run_vkrt_windowed("view --size 160x100 --frames 75 --spp 40 --spp-per-frame 1 --script " + script +
                                   " --json " + json + " --screenshot " + shot);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find(bad), std::string::npos) << "the bad file's error names it:\n" << v.output;
  nlohmann::json j = read_json(json);
  const auto& frames = j["frames"];
  ASSERT_EQ(frames.size(), 75u);
  auto spp = [&](int i) { return frames[size_t(i)]["spp"].get<int>(); };
  auto event_frame = [&](const std::string& kind) {
    for (const auto& e : j["events"])
      if (e["event"] == kind) return e["frame"].get<int>();
    return -1;
  };
  EXPECT_EQ(frames[2]["width"], 160);
  EXPECT_EQ(spp(2), 3);
  // Resize: the new size, accumulation from the start.
  EXPECT_EQ(frames[4]["width"], 120);
  EXPECT_EQ(frames[4]["height"], 80);
  EXPECT_LE(spp(4), 2);
  // Builder switch: the event, then accumulation from the start.
  int built = event_frame("builder");
  ASSERT_GE(built, 8) << j["events"].dump();
  EXPECT_EQ(j["events"][0]["builder"], "sah-binned");
  EXPECT_GT(spp(built - 1), 3);
  EXPECT_EQ(spp(built), 1) << "the frame that installs the new BVH renders its first sample";
  // Minimised: nothing rendered from frame 12 to 14; accumulation goes on after.
  for (int i = 12; i < 15; ++i) EXPECT_FALSE(frames[size_t(i)]["rendered"]) << i;
  EXPECT_EQ(spp(15), spp(11) + 1);
  // The bad file fails and changes nothing: the samples keep adding up.
  int failed = event_frame("load-failed");
  ASSERT_GE(failed, 18) << j["events"].dump();
  EXPECT_NE(j["events"][1]["error"].get<std::string>().find(bad), std::string::npos);
  EXPECT_EQ(spp(failed + 2), spp(17) + failed + 2 - 17) << "a failed load must not restart the accumulation";
  // The good one restarts it, and the run ends on its image at 40 spp.
  int loaded = event_frame("load");
  ASSERT_GE(loaded, 24) << j["events"].dump();
  EXPECT_EQ(j["events"][2]["scene"], good);
  EXPECT_EQ(spp(loaded), 1);
  EXPECT_EQ(frames.back()["spp"], 40);
  std::string ref = test::temp_path("session-ref.png");
  auto r = test::run_vkrt("render " + good + " --width 120 --height 80 --spp 40 --builder sah-binned --quiet -o " + ref);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_png(shot, ref);
}

// On a cold shader cache (a Mesa cache folder of its own, empty) the window
// keeps presenting while the kernels compile in the background (--compile
// background, the interactive default): the first frames render nothing,
// and once the kernels are ready the frames render and never wait again;
// the final image is the headless render's.
TEST(Viewer, KernelsCompileInTheBackgroundOnAColdCache) {
  REQUIRE_DISPLAY();
  const std::filesystem::path cache = test::temp_path("cold-view-cache");
  std::filesystem::remove_all(cache);
  std::string json = test::temp_path("cold.json"), shot = test::temp_path("cold.png");
  auto v = test::run_command("MESA_SHADER_CACHE_DIR='" + cache.string() + "' " + test::display_runner().prefix +
                             std::string(VKRT_BINARY) + " view --size 64x48 --frames 600 --spp 6 --spp-per-frame 1 "
                             "--compile background --json " + json + " --screenshot " + shot);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  nlohmann::json j = read_json(json);
  const auto& frames = j["frames"];
  ASSERT_EQ(frames.size(), 600u);
  EXPECT_TRUE(frames[0]["compiling"].get<bool>()) << "a cold cache: the first frame cannot have its kernels";
  size_t first = 0;
  while (first < frames.size() && frames[first]["compiling"].get<bool>()) ++first;
  ASSERT_LT(first, frames.size()) << "the kernels never became ready";
  for (size_t i = first; i < frames.size(); ++i) ASSERT_FALSE(frames[i]["compiling"].get<bool>()) << i;
  EXPECT_GT(j["first_image_ms"].get<double>(), 0.0);
  EXPECT_EQ(frames.back()["spp"], 6);
  std::string ref = test::temp_path("cold-ref.png");
  auto r = test::run_vkrt("render --width 64 --height 48 --spp 6 --quiet -o " + ref);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_png(shot, ref);
}

// Windows of 1 x 1 and odd sizes render, and equal the headless render.
TEST(Viewer, TinyAndOddWindowSizes) {
  REQUIRE_DISPLAY();
  std::string script = test::temp_path("tiny.txt"), shot = test::temp_path("tiny.png");
  write_text(script, "1 resize 1 1\n4 resize 3 1\n7 resize 1 5\n10 resize 7 3\n");
  std::string json = test::temp_path("tiny.json");
  auto v = test::run_vkrt_windowed("view --size 64x48 --frames 30 --spp 4 --script " + script + " --json " + json +
                                   " --screenshot " + shot);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  nlohmann::json j = read_json(json);
  EXPECT_EQ(j["frames"][2]["width"], 1);
  EXPECT_EQ(j["frames"][2]["height"], 1);
  EXPECT_EQ(j["frames"][8]["height"], 5);
  std::string ref = test::temp_path("tiny-ref.png");
  auto r = test::run_vkrt("render --width 7 --height 3 --spp 4 --quiet -o " + ref);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_png(shot, ref);
}

// Every view mode, sampler and filter, the controls and keys, with the
// validation layers watching; the inspection views look different from the
// shaded image; P writes SCENE-Nspp.png into the working directory.
TEST(Viewer, EveryViewModeAndControlRunsCleanly) {
  REQUIRE_DISPLAY();
  std::string dir = std::filesystem::path(test::temp_path("controls")).string();
  std::filesystem::create_directories(dir);
  std::string script = dir + "/controls.txt", shaded = dir + "/c-shaded.png", heat = dir + "/c-heat.png";
  write_text(script, "3 screenshot " + shaded + "\n"
                     "3 view base-colour\n4 view normals\n5 view primitive\n6 view depth\n7 view heat-triangles\n"
                     "8 view bvh-depth\n9 view heat-nodes\n12 screenshot " + heat + "\n"
                     "12 view shaded\n13 sampler random\n14 sampler r2\n15 filter tent\n16 shadows off\n"
                     "17 ao 2\n18 ao-distance 0.5\n19 exposure 1.5\n20 spp-per-frame auto\n21 key h\n22 key h\n"
                     "22 integrator path\n23 bounces 3\n24 integrator direct\n"
                     "23 orbit 0.4 0.2\n24 zoom 2\n25 pan 0.1 0.1\n26 key f\n27 key r\n28 builder median-spatial\n"
                     "30 key p\n");
  auto v = test::run_vkrt_windowed("view --size 64x48 --frames 34 --spp-per-frame 1 --script " + script, dir);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  Image a = read_png(shaded), b = read_png(heat);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  size_t differ = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) differ += a.pixels[i] != b.pixels[i];
  EXPECT_GT(differ, a.pixels.size() / 2) << "the heat view should not look like the shaded one";
  bool wrote_p = false;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    wrote_p |= entry.path().filename().string().rfind("cornell_box-", 0) == 0;
  EXPECT_TRUE(wrote_p) << "P should write cornell_box-Nspp.png in the working directory:\n" << v.output;
}

// The window shows the display image 1:1 (a still camera at the full size)
// under the overlay; H hides the overlay: the window is then the image.
TEST(Viewer, WindowShowsTheImageUnderTheOverlayAndHHidesIt) {
  REQUIRE_DISPLAY();
  std::string script = test::temp_path("window.txt"), with = test::temp_path("w-overlay.png");
  std::string without = test::temp_path("w-plain.png"), image = test::temp_path("w-image.png");
  write_text(script, "4 window-screenshot " + with + "\n5 key h\n6 window-screenshot " + without + "\n");
  auto v = test::run_vkrt_windowed("view --size 800x600 --frames 7 --spp 4 --spp-per-frame 1 --script " + script +
                                   " --screenshot " + image);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  expect_same_png(without, image);
  Image a = read_png(with), b = read_png(image);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  size_t differ_panel = 0, differ_right = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) {
      bool differ = a.at(x, y) != b.at(x, y);
      if (x < 200 && y < 200) differ_panel += differ;
      if (x >= 500) differ_right += differ;
    }
  EXPECT_GT(differ_panel, 20000u) << "the overlay's panel should cover the top-left corner";
  EXPECT_EQ(differ_right, 0u) << "the panel (about 330 pixels wide) should leave the right of the window alone";
}

// A camera path moves the camera every frame: every frame after the first
// renders the moving camera's preview, the summary says so, and the
// screenshot is the preview's corner, of the size the last frame rendered.
TEST(Viewer, CameraPathRendersPreviewsAndSummarisesThem) {
  REQUIRE_DISPLAY();
  std::string json = test::temp_path("orbit.json"), shot = test::temp_path("orbit.png");
  auto v = test::run_vkrt_windowed("view --size 256x192 --frames 16 --warmup 2 --frame-ms 2 --camera-path orbit --json " + json +
                                   " --screenshot " + shot);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  nlohmann::json j = read_json(json);
  for (size_t i = 1; i < j["frames"].size(); ++i) EXPECT_TRUE(j["frames"][i]["moving"]) << i;
  EXPECT_EQ(j["summary"]["moving"]["frames"], 14);
  EXPECT_GT(j["summary"]["moving"]["fps_median"].get<double>(), 0.0);
  EXPECT_GT(j["first_image_ms"].get<double>(), 0.0);
  double shares = 0;
  for (auto& [name, share] : j["summary"]["all"]["share"].items()) shares += share.get<double>();
  EXPECT_NEAR(shares, 1.0, 1e-6);
  Image s = read_png(shot);
  EXPECT_EQ(s.width, j["frames"].back()["width"].get<uint32_t>());
  EXPECT_EQ(s.height, j["frames"].back()["height"].get<uint32_t>());
  EXPECT_LT(s.width, 256u) << "with a 2 ms budget the preview is smaller than the window";
}

// Without a display: one line that says so, exit code 5, no crash.
TEST(Viewer, NoDisplayIsOneLineAndExitCode5) {
  auto r = test::run_vkrt_with_env("-u DISPLAY -u WAYLAND_DISPLAY", "view --frames 1");
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

// Bad options and scripts are refused before any window or device exists
// (so even without a display), with the problem named.
TEST(Viewer, BadOptionsAreRefusedBeforeAWindowOpens) {
  std::string script = test::temp_path("bad-script.txt");
  write_text(script, "1 resize 10 10\n2 ao -1\n");
  struct Case {
    std::string args, message;
  } cases[] = {{"view --present sometimes", "unknown present mode 'sometimes'"},
               {"view --size 0x10", "option --size: W and H must be in [1, 16384], got '0x10'"},
               {"view --size 640x", "option --size must be W or WxH (pixels), got '640x'"},
               {"view --screenshot x.exr", "--screenshot writes PNG files"},
               {"view --spp-per-frame many", "--spp-per-frame"},
               {"view --script /nonexistent/script.txt", "/nonexistent/script.txt: cannot read the view script"},
               {"view --script " + script, script + ":2: ao: '-1' is outside [0, 1024]"},
               {"view a.glb b.glb", "at most one scene"}};
  for (const Case& c : cases) {
    auto r = test::run_vkrt_with_env("-u DISPLAY -u WAYLAND_DISPLAY", c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find("vkrt view: error: "), std::string::npos) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ": " << r.output;
  }
}

}  // namespace
}  // namespace vkrt

namespace vkrt {
namespace {

// Both PNGs of one size, alike but for float rounding: the viewer poses an
// animated scene on the GPU in float, vkrt render on the CPU in double, so
// a silhouette pixel may fall the other way and a shading normal differ in
// its last bits; no more than 1% of the pixels differ, by 2 at most in 99%
// of the channels.
void expect_alike_png(const std::string& a, const std::string& b) {
  Image x = read_png(a), y = read_png(b);
  ASSERT_EQ(x.width, y.width);
  ASSERT_EQ(x.height, y.height);
  size_t differ = 0, far = 0;
  for (size_t i = 0; i < x.pixels.size(); ++i) {
    if (x.pixels[i] == y.pixels[i]) continue;
    ++differ;
    for (int c = 0; c < 4; ++c) far += std::abs(x.pixels[i][c] - y.pixels[i][c]) * 255.0f > 2.5f;  // 8-bit steps
  }
  EXPECT_LE(differ, x.pixels.size() / 100) << a << " and " << b << " differ in " << differ << " pixels";
  EXPECT_LE(far, 4 * x.pixels.size() / 100) << a << " and " << b << ": " << far << " channels differ by more than 2";
}

std::string write_deforming_scene() {
  const std::string path = test::temp_path("deforming.gltf");
  loader_test::DeformingDoc doc;
  write_text(path, doc.text());
  return path;
}

// Paused at a time T it was sought to, the viewer's image is vkrt render
// --time T's (up to the float pose's rounding): the skins, morph targets and
// normals posed on the GPU are the loader's pose.
TEST(ViewerAnimation, PausedAtATimeShowsTheHeadlessRenderOfThatPose) {
  REQUIRE_DISPLAY();
  const std::string scene = write_deforming_scene();
  const std::string shot = test::temp_path("view-anim.png"), ref = test::temp_path("render-anim.png");
  // Loaded at 0 (its shading normals the loader's pose at 0), then sought to 1.25 by the script.
  const std::string script = test::temp_path("seek.script");
  write_text(script, "1 time 1.25\n");
  const std::string camera = " --eye 1.5,1.5,7 --look-at 1.5,1.2,0 --fov 40";  // not framed: the pose moves the box
  auto v = test::run_vkrt_windowed("view " + scene + " --time 0 --paused --size 80x60 --frames 6 "
                                   "--spp-per-frame 2 --spp 8 --script " + script + " --screenshot " + shot + camera);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("animation 0 'wave' (0.000000 to 2.000000 s): paused, looping"), std::string::npos)
      << v.output;
  EXPECT_EQ(v.output.find("not played"), std::string::npos) << v.output;
  auto r = test::run_vkrt("render " + scene + " --time 1.25 --width 80 --height 60 --spp 8 --quiet -o " + ref + camera);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_alike_png(shot, ref);
}

// Playing: each frame advances by --animation-step and poses the scene
// anew (the update's steps in the JSON), looping at the end; the script's
// pause, time and play act on it; --no-loop stops at the end.
TEST(ViewerAnimation, PlaysLoopsPausesAndSeeks) {
  REQUIRE_DISPLAY();
  const std::string scene = write_deforming_scene();
  const std::string json = test::temp_path("view-anim.json"), script = test::temp_path("anim.script");
  write_text(script, "12 pause\n14 time 0.3\n16 play\n");
  auto v = test::run_vkrt_windowed("view " + scene + " --size 48x32 --frames 20 --spp-per-frame 1 --warmup 0 "
                                   "--animation-step 0.25 --script " + script + " --json " + json);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const nlohmann::json j = read_json(json);
  std::vector<double> times(20, -1);
  for (const auto& f : j["frames"]) {
    if (!f.contains("animation")) continue;
    const auto& a = f["animation"];
    times[f["frame"].get<size_t>()] = a["time"].get<double>();
    EXPECT_GE(a["pose_ms"].get<double>(), 0.0);
    EXPECT_GT(a["refit_ms"].get<double>(), 0.0) << f.dump();
    EXPECT_GE(a["evaluate_ms"].get<double>(), 0.0);
  }
  // Frame 0 poses the start (0), each later one 0.25 s on, wrapping at 2 s.
  for (size_t f = 0; f < 12; ++f) EXPECT_NEAR(times[f], std::fmod(0.25 * double(f), 2.0), 1e-6) << "frame " << f;
  EXPECT_EQ(times[12], -1) << "paused: no new pose";
  EXPECT_EQ(times[13], -1);
  EXPECT_NEAR(times[14], 0.3, 1e-6) << "the script's time";
  EXPECT_EQ(times[15], -1);
  EXPECT_NEAR(times[16], 0.55, 1e-6) << "playing again from there";

  auto once = test::run_vkrt_windowed("view " + scene + " --size 48x32 --frames 12 --spp-per-frame 1 --warmup 0 "
                                      "--animation-step 0.5 --no-loop --json " + json);
  ASSERT_EQ(once.exit_code, 0) << once.output;
  const nlohmann::json k = read_json(json);
  double last = -1;
  size_t posed = 0;
  for (const auto& f : k["frames"])
    if (f.contains("animation")) {
      last = f["animation"]["time"].get<double>();
      ++posed;
    }
  EXPECT_EQ(last, 2.0) << "stops at the end";
  EXPECT_EQ(posed, 5u) << "0, 0.5, 1, 1.5, 2, then no more";

  // From a time before the first key, and through a builder switch (which keeps the time).
  write_text(script, "2 builder hploc\n");
  auto early = test::run_vkrt_windowed("view " + scene + " --size 48x32 --frames 8 --spp-per-frame 1 --warmup 0 "
                                       "--time -0.5 --animation-step 0.25 --script " + script + " --json " + json);
  ASSERT_EQ(early.exit_code, 0) << early.output;
  std::vector<double> seen;
  const nlohmann::json e = read_json(json);
  for (const auto& f : e["frames"])
    if (f.contains("animation")) seen.push_back(f["animation"]["time"].get<double>());
  ASSERT_GE(seen.size(), 6u);
  for (size_t i = 0; i < seen.size(); ++i) EXPECT_NEAR(seen[i], -0.5 + 0.25 * double(i), 1e-6) << "pose " << i;
}

// A file whose animation moves instances only plays in two levels, by its
// top level (gpu/rigid_instances.hpp): sought and paused, the window shows
// vkrt render --time T's two-level image; playing, each posed frame
// rebuilds the top level (its GPU time in the JSON) and poses no vertex,
// through a builder switch.
TEST(ViewerAnimation, RigidInstancesPlayByTheTopLevel) {
  REQUIRE_DISPLAY();
  const std::string scene = test::temp_path("rigid.gltf");
  loader_test::RigidDoc doc;
  write_text(scene, doc.text());
  const std::string shot = test::temp_path("view-rigid.png"), ref = test::temp_path("render-rigid.png");
  const std::string script = test::temp_path("rigid.script");
  write_text(script, "1 time 1.2\n");
  const std::string camera = " --eye 0,1,6 --look-at 0,0.4,0 --fov 50";
  auto v = test::run_vkrt_windowed("view " + scene + " --time 0 --paused --size 80x60 --frames 6 --spp-per-frame 2 "
                                   "--spp 8 --script " + script + " --screenshot " + shot + camera);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("two levels: 1 distinct meshes, 4 instances"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("the animation moves instances only: each frame rebuilds the top level"), std::string::npos)
      << v.output;
  auto r = test::run_vkrt("render " + scene + " --time 1.2 --width 80 --height 60 --spp 8 --quiet -o " + ref + camera);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_alike_png(shot, ref);

  const std::string json = test::temp_path("view-rigid.json");
  write_text(script, "4 builder sah-binned\n");
  auto play = test::run_vkrt_windowed("view " + scene + " --size 48x32 --frames 8 --spp-per-frame 1 --warmup 0 "
                                      "--animation-step 0.25 --script " + script + " --json " + json);
  ASSERT_EQ(play.exit_code, 0) << play.output;
  size_t posed = 0;
  const nlohmann::json frames = read_json(json)["frames"];
  for (const auto& f : frames) {
    if (!f.contains("animation")) continue;
    ++posed;
    EXPECT_GT(f["animation"]["top_gpu_ms"].get<double>(), 0.0) << f.dump();
    EXPECT_EQ(f["animation"]["pose_ms"].get<double>(), 0.0) << f.dump();
    EXPECT_EQ(f["animation"]["refit_ms"].get<double>(), 0.0) << f.dump();
  }
  EXPECT_GE(posed, 7u);
}

}  // namespace
}  // namespace vkrt
