// Issue 22, item 8: the install and the Debian package. tools/package
// makes a .deb of this build; its contents and control fields are what a
// Debian machine needs, and the vkrt inside it, extracted anywhere
// (dpkg-deb -x), renders the built-in scene from another working folder.
#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "image/image.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

namespace fs = std::filesystem;

bool has_line(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Package, DebianPackageInstallsAndRenders) {
  if (test::run_command("command -v dpkg-deb && command -v dpkg-shlibdeps").exit_code != 0)
    GTEST_SKIP() << "dpkg-deb or dpkg-shlibdeps missing (Debian package dpkg-dev)";
  const fs::path dir = test::temp_path("package");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string build = fs::path(VKRT_BINARY).parent_path().string();
  test::RunResult made = test::run_command(std::string(VKRT_SOURCE_DIR) + "/tools/package " + build + " " + dir.string());
  ASSERT_EQ(made.exit_code, 0) << made.output;
  EXPECT_EQ(std::count(made.output.begin(), made.output.end(), '\n'), 1) << "one line, the package: " << made.output;
  std::string deb = made.output.substr(0, made.output.find('\n'));
  ASSERT_TRUE(fs::exists(deb)) << made.output;
  EXPECT_EQ(fs::path(deb).filename().string().rfind("vkrt_", 0), 0u) << deb;

  // The files: the command, the README, the user guide and the copyright.
  const test::RunResult files = test::run_command("dpkg-deb -c " + deb);
  ASSERT_EQ(files.exit_code, 0) << files.output;
  for (const char* f : {"./usr/bin/vkrt", "./usr/share/doc/vkrt/README.md", "./usr/share/doc/vkrt/docs/user-guide.md",
                        "./usr/share/doc/vkrt/docs/commands.md", "./usr/share/doc/vkrt/copyright"})
    EXPECT_TRUE(has_line(files.output, f)) << f << " not in:\n" << files.output;

  // The control fields: the libraries it links and a Vulkan driver.
  const test::RunResult depends = test::run_command("dpkg-deb -f " + deb + " Depends");
  ASSERT_EQ(depends.exit_code, 0) << depends.output;
  for (const char* p : {"libvulkan1", "libglfw3", "libc6", "libstdc++6", "mesa-vulkan-drivers | vulkan-icd"})
    EXPECT_TRUE(has_line(depends.output, p)) << p << " not in Depends: " << depends.output;
  EXPECT_EQ(test::run_command("dpkg-deb -f " + deb + " Package").output, "vkrt\n");

  // Extracted into a folder of its own and run from another working folder.
  const fs::path root = dir / "root";
  ASSERT_EQ(test::run_command("dpkg-deb -x " + deb + " " + root.string()).exit_code, 0);
  const fs::path image = dir / "default.png";
  const test::RunResult r = test::run_command("cd / && " + (root / "usr/bin/vkrt").string() +
                                              " render --size 32x24 --spp 2 -o " + image.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Image out = read_png(image.string());
  EXPECT_EQ(out.width, 32u);
  EXPECT_EQ(out.height, 24u);
  EXPECT_TRUE(has_line(r.output, "loaded built-in scenes/cornell_box.gltf: 32 triangles")) << r.output;
  const test::RunResult version = test::run_command((root / "usr/bin/vkrt").string() + " --version");
  EXPECT_EQ(version.exit_code, 0) << version.output;
}

}  // namespace
}  // namespace vkrt
