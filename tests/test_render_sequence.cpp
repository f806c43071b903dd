// vkrt render --frames A:B --fps F (docs/user-guide.md, "Animation
// sequences"): frame f posed at f / F seconds, named by f alone (a printf
// pattern or STEM-NNNN.EXT), one progress bar over the sequence and a line
// per frame; two processes rendering disjoint ranges into one folder write
// the very files one process writes; the option's refusals.
#include <filesystem>
#include <fstream>
#include <iterator>

#include "test_loader_doc.hpp"
#include "test_support.hpp"

namespace loader_test {
namespace {

class RenderSequence : public LoaderTest {
 protected:
  // The triangle slides along +x, half a unit in a second.
  std::string sliding() {
    AnimatedDoc a;
    a.channel(a.sampler({0.0f, 1.0f}, a.vec3s({{0, 0, 0}, {0.5f, 0, 0}})), "translation");
    return write("slide.gltf", a.text());
  }
};

std::string bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  EXPECT_TRUE(f) << "missing " << p;
  return std::string((std::istreambuf_iterator<char>(f)), {});
}

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST_F(RenderSequence, DisjointRangesInTwoProcessesWriteTheOneProcessFiles) {
  const std::string scene = sliding();
  const std::string common = " --fps 4 --size 32 --spp 2 --integrator direct";
  const fs::path one = dir_ / "one", two = dir_ / "two";
  auto r = vkrt::test::run_vkrt("render " + scene + " --frames 0:3 -o " + (one / "frame_%04d.png").string() + common);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // A line per frame, one bar over the sequence (32 x 32 x 2 spp x 4 frames).
  for (int f = 0; f < 4; ++f) EXPECT_EQ(count(r.output, "frame_000" + std::to_string(f) + ".png: 32x32"), 1u) << r.output;
  EXPECT_EQ(count(r.output, "100.0% of 0.01M samples"), 1u) << r.output;
  EXPECT_EQ(count(r.output, "loaded "), 1u) << r.output;  // later frames are posed silently
  for (const char* range : {"0:1", "2:3"}) {
    auto part = vkrt::test::run_vkrt("render " + scene + " --frames " + range + " -o " + (two / "frame_%04d.png").string() + common);
    ASSERT_EQ(part.exit_code, 0) << part.output;
  }
  for (int f = 0; f < 4; ++f) {
    const std::string name = "frame_000" + std::to_string(f) + ".png";
    EXPECT_TRUE(bytes_of(one / name) == bytes_of(two / name)) << name << " differs";
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(two), fs::directory_iterator{}), 4);
  // With depth of field focused on a pixel: the focus is traced on the
  // pose at time 0 in every process too.
  const std::string lens = common + " --aperture 0.05 --focus-on 16,16";
  const fs::path lens_one = dir_ / "lens-one", lens_two = dir_ / "lens-two";
  ASSERT_EQ(vkrt::test::run_vkrt("render " + scene + " --frames 0:3 -o " + (lens_one / "f%d.png").string() + lens).exit_code, 0);
  ASSERT_EQ(vkrt::test::run_vkrt("render " + scene + " --frames 3:3 -o " + (lens_two / "f%d.png").string() + lens).exit_code, 0);
  EXPECT_TRUE(bytes_of(lens_one / "f3.png") == bytes_of(lens_two / "f3.png")) << "--focus-on depends on the range";
  // The triangle moved: the first and last frames differ.
  EXPECT_TRUE(bytes_of(one / "frame_0000.png") != bytes_of(one / "frame_0003.png"));
  // Frame 2 of a sequence is --time 0.5 (2 / 4 fps) rendered alone (with
  // one camera: a sequence frames the pose at time 0, a still its own).
  const std::string eye = " --eye 0.5,0.4,3 --look-at 0.5,0.4,0";
  auto frame = vkrt::test::run_vkrt("render " + scene + " --frames 2:2 -o " + (dir_ / "f%d.png").string() + common + eye);
  ASSERT_EQ(frame.exit_code, 0) << frame.output;
  auto still = vkrt::test::run_vkrt("render " + scene + " --time 0.5 -o " + (dir_ / "still.png").string() +
                                    " --size 32 --spp 2 --integrator direct" + eye);
  ASSERT_EQ(still.exit_code, 0) << still.output;
  EXPECT_TRUE(bytes_of(dir_ / "still.png") == bytes_of(dir_ / "f2.png"));
}

TEST_F(RenderSequence, NamesAndRefusals) {
  const std::string scene = sliding();
  const std::string out = (dir_ / "s.png").string();
  auto r = vkrt::test::run_vkrt("render " + scene + " --frames 7:8 --fps 10 --size 8 --spp 1 -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "s-0007.png") && fs::exists(dir_ / "s-0008.png")) << r.output;
  auto builtin = vkrt::test::run_vkrt("render --frames 0:1 --size 8 --spp 1 -o " + out);
  EXPECT_EQ(builtin.exit_code, 1) << builtin.output;
  EXPECT_NE(builtin.output.find("the built-in scene has no animation"), std::string::npos) << builtin.output;
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--frames 3:1", "--frames A:B needs A <= B"},
           {"--frames 1-3", "--frames must be A:B"},
           {"--frames 0:1 --turntable 2", "--frames and --turntable both make frames"},
           {"--frames 0:1 --time 0.5", "--frames poses each frame at its own time"},
           {"--fps 30", "--fps applies to --frames"},
           {"--frames 0:1 -o " + (dir_ / "x_%d_%d.png").string(), "takes one %d or %0Nd"}}) {
    auto bad = vkrt::test::run_vkrt("render " + scene + " --size 8 --spp 1 -o " + out + " " + args);
    EXPECT_EQ(bad.exit_code, 1) << args << "\n" << bad.output;
    EXPECT_NE(bad.output.find(message), std::string::npos) << args << "\n" << bad.output;
  }
}

}  // namespace
}  // namespace loader_test
