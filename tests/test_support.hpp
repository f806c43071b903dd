// Shared test fixtures: one Vulkan context per test process with the
// validation layers on (any validation message fails the process, see
// test_main.cpp), paths to the scenes, and small geometry generators.
#pragma once
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "check.hpp"
#include "ray.h"
#include "ref/numerics_cases.hpp"
#include "scene/scene.hpp"
#include "vk/context.hpp"

namespace vkrt::test {

// Expects `f` to throw vkrt::Error whose message contains every one of `parts`.
template <class F>
void expect_error(F f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no error thrown";
  } catch (const Error& e) {
    for (const std::string& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

Context& context();
// A second context with bufferDeviceAddress left off, as on a device
// without it: the binding paths of the passes that otherwise use addresses.
Context& context_without_addresses();
// The validation messages of both contexts so far (test_main fails on any).
std::vector<std::string> take_all_validation_messages();
// Destroys both contexts (test_main, before the exit handlers: the
// validation layer's own statics may be gone by then).
void destroy_contexts();
bool context_created();

std::string shared_scenes_dir();       // ../shared/scenes (absolute)
bool shared_scenes_present();
std::string source_dir();

// Random triangles inside [-1, 1]^3 (deterministic for a seed).
std::vector<glm::vec3> random_triangles(uint32_t count, uint32_t seed, float size = 0.1f);

// Rays: a pinhole camera looking at the bounds from the front, w x h.
std::vector<gpu::Ray> camera_rays(const Bounds& bounds, uint32_t width, uint32_t height);
// Random rays between random points of the (slightly enlarged) bounds.
std::vector<gpu::Ray> random_rays(const Bounds& bounds, uint32_t count, uint32_t seed);

}  // namespace vkrt::test

namespace vkrt::test {

struct SharedScene {
  std::string name;  // folder/file without extension, sanitised for test names
  std::string path;  // absolute
  uint32_t triangles = 0;
};
// Scenes of ../shared/scenes/manifest.json with at most max_triangles (empty if absent).
std::vector<SharedScene> shared_scenes(uint32_t max_triangles = UINT32_MAX);
// The same, or one placeholder {"absent", "", 0} for cases that then skip.
std::vector<SharedScene> shared_scenes_or_placeholder();
void PrintTo(const SharedScene& scene, std::ostream* os);

Bounds bounds_of(const std::vector<glm::vec3>& positions);

// The CTS-style split unit square (ref/numerics_cases.hpp).
using vkrt::split_square;

// The vkrt binary of this build run as a separate process.
struct RunResult {
  int exit_code;
  std::string output;  // stdout and stderr
};
RunResult run_vkrt(const std::string& args);
// A shell command line, its output and exit code.
RunResult run_command(const std::string& command);
// The same with env(1) arguments before it (e.g. "-u DISPLAY").
RunResult run_vkrt_with_env(const std::string& env, const std::string& args);
// vkrt sent `signal` (INT, TERM) after `seconds` (coreutils timeout); the
// exit code is vkrt's own.
RunResult run_vkrt_signalled(const std::string& signal, double seconds, const std::string& args);

// Windowed commands (vkrt view): run directly when DISPLAY or
// WAYLAND_DISPLAY is set, else under xvfb-run (a private X server, its
// number chosen from this process's id so that parallel tests do not
// collide). `available` is false, with the reason, when neither works.
struct DisplayRunner {
  bool available = false;
  std::string prefix;  // put before the vkrt binary
  std::string why;
};
const DisplayRunner& display_runner();
// `cwd`: the folder to run in (empty: the test's own).
RunResult run_vkrt_windowed(const std::string& args, const std::string& cwd = "");

// A path in this test process's own temporary folder (created on first use).
std::string temp_path(const std::string& name);

}  // namespace vkrt::test
