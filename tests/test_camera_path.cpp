// Scripted camera paths (CameraPath): the built-in orbit (ends where it
// began, uniform angle, constant distance and elevation), key files
// (interpolation, defaults, re-orthogonalised up, frame spacing) and every
// malformed key file rejected with the file name and the problem.
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "check.hpp"
#include "render/camera_path.hpp"
#include "render/camera_setup.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using test::temp_path;

constexpr float kTol = 1e-5f;
constexpr float kPi = 3.14159265f;

Bounds test_box() {
  Bounds b;
  b.grow(glm::vec3(1.0f, -1.0f, 2.0f));
  b.grow(glm::vec3(5.0f, 3.0f, 4.0f));
  return b;
}

void expect_near(glm::vec3 a, glm::vec3 b, float tol) {
  EXPECT_LE(glm::length(a - b), tol) << "(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y
                                     << ", " << b.z << ")";
}

void expect_orthonormal(const Camera& c) {
  EXPECT_NEAR(glm::length(c.forward), 1.0f, kTol);
  EXPECT_NEAR(glm::length(c.up), 1.0f, kTol);
  EXPECT_NEAR(glm::dot(c.forward, c.up), 0.0f, kTol);
  EXPECT_TRUE(std::isfinite(c.position.x + c.position.y + c.position.z + c.yfov));
}

std::string write_file(const std::string& name, const std::string& text) {
  std::string path = temp_path(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// ---- the built-in orbit ---------------------------------------------------------

TEST(CameraPath, OrbitStartsAndEndsAtStart) {
  Camera start = frame_camera(test_box());
  glm::vec3 pivot = test_box().centre();
  float distance = glm::length(start.position - pivot);
  CameraPath path = CameraPath::orbit(start, pivot);
  for (float s : {0.0f, 1.0f}) {
    Camera c = path.at(s, start);
    expect_near(c.position, start.position, kTol * distance);
    expect_near(c.forward, start.forward, kTol);
    expect_near(c.up, start.up, kTol);
    EXPECT_EQ(c.yfov, start.yfov);
  }
  expect_near(path.at(-1.0f, start).position, start.position, kTol * distance);  // clamped
  expect_near(path.at(2.0f, start).position, start.position, kTol * distance);
}

TEST(CameraPath, OrbitHalfwayIsOppositeThePivot) {
  Camera start = frame_camera(test_box());
  glm::vec3 pivot = test_box().centre();
  glm::vec3 offset = start.position - pivot;
  Camera half = CameraPath::orbit(start, pivot).at(0.5f, start);
  expect_near(half.position, pivot + glm::vec3(-offset.x, offset.y, -offset.z), kTol * glm::length(offset));
  expect_near(half.forward, glm::vec3(-start.forward.x, start.forward.y, -start.forward.z), kTol);
}

TEST(CameraPath, OrbitKeepsDistanceAndElevationAtUniformAngle) {
  Camera start;  // a glTF-like camera that does not look at the pivot
  start.position = {7.0f, 4.0f, -2.0f};
  start.forward = glm::normalize(glm::vec3(-1.0f, -0.3f, 0.2f));
  start.up = glm::normalize(glm::cross(glm::cross(start.forward, glm::vec3(0, 1, 0)), start.forward));
  glm::vec3 pivot = test_box().centre();
  glm::vec3 offset = start.position - pivot;
  float distance = glm::length(offset);
  CameraPath path = CameraPath::orbit(start, pivot);
  for (int i = 0; i <= 16; ++i) {
    float s = float(i) / 16.0f;
    Camera c = path.at(s, start);
    glm::vec3 o = c.position - pivot;
    EXPECT_NEAR(glm::length(o), distance, kTol * distance) << s;
    EXPECT_NEAR(o.y, offset.y, kTol * distance) << s;
    // The horizontal offset is turned by 2 pi s about +Y.
    float angle = 2.0f * kPi * s;
    glm::vec3 expected(std::cos(angle) * offset.x + std::sin(angle) * offset.z, offset.y,
                       std::cos(angle) * offset.z - std::sin(angle) * offset.x);
    expect_near(o, expected, 1e-5f * distance);
    expect_orthonormal(c);
  }
}

TEST(CameraPath, OrbitOfCameraLookingAtPivotKeepsLookingAtIt) {
  Camera start = frame_camera(test_box());
  glm::vec3 pivot = test_box().centre();
  CameraPath path = CameraPath::orbit(start, pivot);
  for (uint32_t i = 0; i < 10; ++i) {
    Camera c = path.frame(i, 10, start);
    expect_near(c.forward, glm::normalize(pivot - c.position), kTol);
    EXPECT_GT(c.up.y, 0.0f);
  }
}

// ---- key files ----------------------------------------------------------------------

TEST(CameraPath, TwoKeyFileInterpolatesMidpoint) {
  std::string path = write_file("two.json", R"({"keys": [
      {"position": [0, 0, 10], "target": [0, 0, 0], "yfov_deg": 30},
      {"position": [10, 4, 0], "target": [2, 2, 2], "up": [0, 2, 0], "yfov_deg": 60}]})");
  Camera start;
  CameraPath camera_path = CameraPath::load(path, start);
  Camera mid = camera_path.at(0.5f, start);
  expect_near(mid.position, {5.0f, 2.0f, 5.0f}, kTol * 10.0f);
  expect_near(mid.forward, glm::normalize(glm::vec3(1, 1, 1) - glm::vec3(5, 2, 5)), kTol);
  EXPECT_NEAR(mid.yfov, glm::radians(45.0f), kTol);
  EXPECT_GT(mid.up.y, 0.0f);
  expect_orthonormal(mid);
  Camera first = camera_path.at(0.0f, start), last = camera_path.at(1.0f, start);
  EXPECT_EQ(first.position, glm::vec3(0, 0, 10));
  EXPECT_EQ(last.position, glm::vec3(10, 4, 0));
  expect_near(first.forward, {0.0f, 0.0f, -1.0f}, kTol);
  EXPECT_NEAR(last.yfov, glm::radians(60.0f), kTol);
}

TEST(CameraPath, KeysAreEvenlySpaced) {
  std::string path = write_file("three.json", R"({"keys": [
      {"position": [0, 0, 0], "target": [0, 0, -1]},
      {"position": [1, 0, 0], "target": [1, 0, -1]},
      {"position": [1, 3, 0], "target": [1, 3, -1]}]})");
  Camera start;
  CameraPath camera_path = CameraPath::load(path, start);
  expect_near(camera_path.at(0.5f, start).position, {1, 0, 0}, kTol);
  expect_near(camera_path.at(0.25f, start).position, {0.5f, 0, 0}, kTol);
  expect_near(camera_path.at(0.75f, start).position, {1, 1.5f, 0}, kTol);
}

TEST(CameraPath, OptionalFieldsTakeWorldUpAndStartFov) {
  std::string path = write_file("defaults.json", R"({"keys": [
      {"position": [0, 1, 5], "target": [0, 0, 0]}, {"position": [5, 1, 0], "target": [0, 0, 0]}]})");
  Camera start;
  start.yfov = 0.6f;
  CameraPath camera_path = CameraPath::load(path, start);
  ASSERT_EQ(camera_path.keys().size(), 2u);
  EXPECT_EQ(camera_path.keys()[0].up, glm::vec3(0, 1, 0));
  EXPECT_EQ(camera_path.keys()[0].yfov, 0.0f);
  for (float s : {0.0f, 0.3f, 1.0f}) {
    Camera c = camera_path.at(s, start);
    EXPECT_EQ(c.yfov, 0.6f);
    EXPECT_NEAR(glm::dot(glm::normalize(glm::cross(c.forward, glm::vec3(0, 1, 0))), c.up), 0.0f, kTol);  // no roll
    expect_orthonormal(c);
  }
}

TEST(CameraPath, UpIsReorthogonalised) {
  std::string path = write_file("slanted_up.json", R"({"keys": [
      {"position": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 1]},
      {"position": [0, 5, 5], "target": [0, 0, 0], "up": [1, 1, -3]}]})");
  Camera start;
  CameraPath camera_path = CameraPath::load(path, start);
  for (float s : {0.0f, 0.5f, 1.0f}) expect_orthonormal(camera_path.at(s, start));
  expect_near(camera_path.at(0.0f, start).up, {0, 1, 0}, kTol);
}

TEST(CameraPath, SwappedPositionAndTargetStayFinite) {
  // Midway, position and target meet: no view direction of their own.
  std::string path = write_file("swap.json", R"({"keys": [
      {"position": [0, 0, 1], "target": [0, 0, -1]}, {"position": [0, 0, -1], "target": [0, 0, 1]}]})");
  Camera start;
  CameraPath camera_path = CameraPath::load(path, start);
  for (float s : {0.0f, 0.49f, 0.5f, 0.51f, 1.0f}) expect_orthonormal(camera_path.at(s, start));
}

TEST(CameraPath, FramesAreEvenlySpacedFromStartToEnd) {
  Camera start = frame_camera(test_box());
  CameraPath path = CameraPath::orbit(start, test_box().centre());
  auto same = [](const Camera& a, const Camera& b) { return std::memcmp(&a, &b, sizeof(Camera)) == 0; };
  EXPECT_TRUE(same(path.frame(0, 1, start), path.at(0.0f, start)));
  EXPECT_TRUE(same(path.frame(0, 5, start), path.at(0.0f, start)));
  EXPECT_TRUE(same(path.frame(1, 5, start), path.at(0.25f, start)));
  EXPECT_TRUE(same(path.frame(4, 5, start), path.at(1.0f, start)));
  EXPECT_TRUE(same(path.frame(9, 5, start), path.at(1.0f, start)));  // past the end: clamped
  EXPECT_THROW(path.frame(0, 0, start), Error);
  EXPECT_TRUE(same(path.at(std::numeric_limits<float>::quiet_NaN(), start), path.at(0.0f, start)));
}

// ---- malformed key files ------------------------------------------------------------

TEST(CameraPath, MalformedFileNamesFileAndProblem) {
  const std::string good = R"({"position": [0, 0, 5], "target": [0, 0, 0]})";
  struct Case {
    const char* name;
    std::string text;
    const char* problem;
  };
  std::vector<Case> cases = {
      {"not_json", "{\"keys\": [", "not valid JSON"},
      {"not_object", "[1, 2]", "expected an object"},
      {"no_keys", "{\"frames\": []}", "missing \"keys\""},
      {"keys_not_array", "{\"keys\": 3}", "keys: expected an array"},
      {"no_key", "{\"keys\": []}", "at least 2 keys"},
      {"one_key", "{\"keys\": [" + good + "]}", "at least 2 keys, has 1"},
      {"key_not_object", "{\"keys\": [" + good + ", 7]}", "keys[1]: expected an object"},
      {"missing_position", "{\"keys\": [" + good + ", {\"target\": [0, 0, 0]}]}", "keys[1]: missing \"position\""},
      {"missing_target", "{\"keys\": [{\"position\": [0, 0, 1]}, " + good + "]}", "keys[0]: missing \"target\""},
      {"position_string", "{\"keys\": [" + good + ", {\"position\": \"here\", \"target\": [0, 0, 0]}]}",
       "keys[1].position: expected an array of 3 numbers"},
      {"position_two", "{\"keys\": [" + good + ", {\"position\": [1, 2], \"target\": [0, 0, 0]}]}",
       "keys[1].position: expected an array of 3 numbers"},
      {"target_bool", "{\"keys\": [" + good + ", {\"position\": [1, 2, 3], \"target\": [0, true, 0]}]}",
       "keys[1].target[1]: expected a number"},
      {"non_finite", "{\"keys\": [" + good + ", {\"position\": [1e39, 2, 3], \"target\": [0, 0, 0]}]}",
       "keys[1].position[0]: non-finite number"},
      {"same_points", "{\"keys\": [" + good + ", {\"position\": [1, 2, 3], \"target\": [1, 2, 3]}]}",
       "keys[1]: position == target"},
      {"up_parallel", "{\"keys\": [" + good + ", {\"position\": [0, 5, 0], \"target\": [0, 0, 0]}]}",
       "keys[1].up: parallel to the view direction"},
      {"up_zero", "{\"keys\": [" + good + ", {\"position\": [0, 5, 1], \"target\": [0, 0, 0], \"up\": [0, 0, 0]}]}",
       "keys[1].up: is zero"},
      {"up_type", "{\"keys\": [" + good + ", {\"position\": [0, 5, 1], \"target\": [0, 0, 0], \"up\": {}}]}",
       "keys[1].up: expected an array of 3 numbers"},
      {"fov_type", "{\"keys\": [" + good + ", {\"position\": [0, 5, 1], \"target\": [0, 0, 0], \"yfov_deg\": \"45\"}]}",
       "keys[1].yfov_deg: expected a number"},
      {"fov_range", "{\"keys\": [" + good + ", {\"position\": [0, 5, 1], \"target\": [0, 0, 0], \"yfov_deg\": 180}]}",
       "keys[1].yfov_deg: must be in (0, 180)"},
      {"unknown_field", "{\"keys\": [" + good + ", {\"position\": [0, 5, 1], \"target\": [0, 0, 0], \"yfov\": 1}]}",
       "keys[1]: unknown field \"yfov\""},
  };
  Camera start;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::string path = write_file(std::string("bad_") + c.name + ".json", c.text);
    try {
      CameraPath::load(path, start);
      ADD_FAILURE() << "no error thrown";
    } catch (const Error& e) {
      std::string message = e.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_NE(message.find(c.problem), std::string::npos) << message;
    }
  }
}

TEST(CameraPath, UnreadableFileNamesFile) {
  std::string path = temp_path("no_such_camera_path.json");
  try {
    CameraPath::load(path, Camera{});
    ADD_FAILURE() << "no error thrown";
  } catch (const Error& e) {
    std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace vkrt
