// Device faults (issue 14, 7a): the library throws a typed DeviceFault, and
// the CLI gives one line and its exit code (4: device lost or a fence
// timeout, 6: out of memory) instead of an abort.
#include <filesystem>

#include <gtest/gtest.h>

#include "test_support.hpp"
#include "vk/vk_check.hpp"

namespace vkrt {
namespace {

DeviceFault::Kind fault_kind(VkResult result) {
  try {
    fail_vk(result, "vkSomething()", "file.cpp", 1);
  } catch (const DeviceFault& f) {
    EXPECT_NE(std::string(f.what()).find(vk_result_name(result)), std::string::npos) << f.what();
    return f.kind;
  }
  ADD_FAILURE() << vk_result_name(result) << " did not throw a DeviceFault";
  return DeviceFault::Kind::Timeout;
}

TEST(Faults, DeviceLostAndOutOfMemoryAreTypedErrors) {
  EXPECT_EQ(fault_kind(VK_ERROR_DEVICE_LOST), DeviceFault::Kind::DeviceLost);
  EXPECT_EQ(fault_kind(VK_ERROR_OUT_OF_DEVICE_MEMORY), DeviceFault::Kind::OutOfMemory);
  EXPECT_EQ(fault_kind(VK_ERROR_OUT_OF_HOST_MEMORY), DeviceFault::Kind::OutOfMemory);
  // Other failures stay plain errors (exit code 1).
  try {
    fail_vk(VK_ERROR_INITIALIZATION_FAILED, "vkSomething()", "file.cpp", 1);
    ADD_FAILURE() << "no throw";
  } catch (const DeviceFault&) {
    ADD_FAILURE() << "VK_ERROR_INITIALIZATION_FAILED is not a device fault";
  } catch (const Error&) {
  }
}

// A render whose work outlasts VKRT_FENCE_TIMEOUT_S: one line naming the
// limit, exit code 4, no image, and no hang or abort on the way out (the
// device may still be working: its objects are left to the process's exit).
TEST(Faults, AFenceTimeoutIsOneLineAndExitCode4) {
  const std::string out = test::temp_path("timeout/render.png");
  test::RunResult r = test::run_vkrt_with_env("VKRT_FENCE_TIMEOUT_S=0.0001",
                                  "render -o " + out + " --spp 256 --width 256 --height 256");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("did not finish within VKRT_FENCE_TIMEOUT_S (0.0001 s"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(out).parent_path())) << "the folder it made stays";
}

// A timed-out device ends the whole command (exit 4): a bench does not
// record the step as skipped and go on submitting work behind it.
TEST(Faults, ABenchWhoseDeviceTimesOutExits4) {
  test::RunResult r = test::run_vkrt_with_env(
      "VKRT_FENCE_TIMEOUT_S=0.00001", "bench " + test::source_dir() + "/scenes/cornell_box.gltf --builders "
                                      "sah-sweep,median-object --rays primary,shadow --layouts bvh2,bvh8 --reps 1 "
                                      "--size 512 --no-render-frame");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("did not finish within VKRT_FENCE_TIMEOUT_S"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace vkrt
