// The viewer's camera maths (CameraRig), without a window: the start camera
// kept bit for bit, the initial pivot, orthonormal and roll-free orientation
// with the pitch clamp at the poles (a top view included), orbit, zoom, pan,
// fly, look, framing both fields of view, degenerate bounds and aspects, and
// the change counter.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "render/camera_rig.hpp"
#include "render/camera_setup.hpp"

namespace vkrt {
namespace {

constexpr float kTol = 1e-5f;
constexpr float kPi = 3.14159265f;
const glm::vec3 kY{0.0f, 1.0f, 0.0f};

Bounds box(glm::vec3 lo, glm::vec3 hi) {
  Bounds b;
  b.grow(lo);
  b.grow(hi);
  return b;
}

// An off-centre box: centre (3, 1, 3), diagonal 6.
Bounds test_box() { return box({1.0f, -1.0f, 2.0f}, {5.0f, 3.0f, 4.0f}); }

bool same_bits(const Camera& a, const Camera& b) { return std::memcmp(&a, &b, sizeof(Camera)) == 0; }

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

float angle_between(glm::vec3 a, glm::vec3 b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

glm::vec3 flat_dir(glm::vec3 v) { return glm::normalize(glm::vec3(v.x, 0.0f, v.z)); }

glm::vec3 rotate_y(glm::vec3 v, float a) {
  return {std::cos(a) * v.x + std::sin(a) * v.z, v.y, std::cos(a) * v.z - std::sin(a) * v.x};
}

// A rotation of `up` about `forward` by `roll` radians.
Camera rolled(Camera c, float roll) {
  glm::vec3 right = glm::cross(c.forward, c.up);
  c.up = std::cos(roll) * c.up - std::sin(roll) * right;
  return c;
}

Camera top_view() {
  Camera c;
  c.position = {0.0f, 10.0f, 0.0f};
  c.forward = {0.0f, -1.0f, 0.0f};
  c.up = {0.0f, 0.0f, -1.0f};
  return c;
}

// Unit forward and up, orthogonal, everything finite.
void expect_valid(const CameraRig& rig) {
  const Camera& c = rig.camera();
  EXPECT_TRUE(finite(c.position) && finite(c.forward) && finite(c.up) && std::isfinite(c.yfov));
  EXPECT_NEAR(glm::length(c.forward), 1.0f, kTol);
  EXPECT_NEAR(glm::length(c.up), 1.0f, kTol);
  EXPECT_NEAR(glm::dot(c.forward, c.up), 0.0f, kTol);
  EXPECT_TRUE(finite(rig.pivot()));
  EXPECT_GT(rig.pivot_distance(), 0.0f);
  // Relative to the distance, or to the coordinates where those are larger
  // (a camera zoomed close to a pivot far from the origin).
  float coordinates = glm::length(c.position) + glm::length(rig.pivot());
  EXPECT_NEAR(glm::length(c.position - rig.pivot()), rig.pivot_distance(),
              std::max(kTol * rig.pivot_distance(), 1e-6f * coordinates));
}

// No roll: up in the plane of forward and +Y, on the +Y side.
void expect_no_roll(const Camera& c) {
  glm::vec3 normal = glm::normalize(glm::cross(c.forward, kY));
  EXPECT_NEAR(glm::dot(c.up, normal), 0.0f, kTol);
  EXPECT_GT(c.up.y, 0.0f);
}

void expect_near(glm::vec3 a, glm::vec3 b, float tol) {
  EXPECT_LE(glm::length(a - b), tol) << "(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y
                                     << ", " << b.z << ")";
}

void expect_same_camera(const Camera& a, const Camera& b, float distance) {
  expect_near(a.position, b.position, kTol * distance);
  expect_near(a.forward, b.forward, kTol);
  expect_near(a.up, b.up, kTol);
  EXPECT_EQ(a.yfov, b.yfov);
}

// ---- start, pivot, scale --------------------------------------------------------

TEST(CameraRig, StartCameraIsReturnedBitIdentically) {
  Camera gltf = rolled(frame_camera(test_box(), 0.6f), 0.2f);
  gltf.position = {-0.0f, 1e-30f, 3.0000002f};
  for (const Camera& start : {frame_camera(test_box()), gltf, top_view()}) {
    CameraRig rig(start, test_box());
    EXPECT_TRUE(same_bits(rig.camera(), start));
  }
}

TEST(CameraRig, ResetRestoresStartBitIdentically) {
  Camera start = rolled(frame_camera(test_box()), 0.1f);
  start.position.x = -0.0f;
  CameraRig rig(start, test_box());
  glm::vec3 pivot = rig.pivot();
  float distance = rig.pivot_distance();
  rig.orbit(0.7f, -0.2f);
  rig.zoom(3.0f);
  rig.pan(0.2f, 0.1f);
  rig.fly({1.0f, 0.0f, 1.0f}, 0.5f, true);
  rig.look(0.1f, 0.1f);
  rig.frame(box({0, 0, 0}, {1, 1, 1}), 2.0f);
  ASSERT_FALSE(same_bits(rig.camera(), start));
  uint64_t before = rig.version();
  rig.reset();
  EXPECT_TRUE(same_bits(rig.camera(), start));
  EXPECT_EQ(rig.pivot(), pivot);
  EXPECT_EQ(rig.pivot_distance(), distance);
  EXPECT_TRUE(rig.changed_since(before));
}

TEST(CameraRig, PivotOfFrameCameraIsBoundsCentre) {
  Bounds b = test_box();
  Camera start = frame_camera(b);
  CameraRig rig(start, b);
  expect_near(rig.pivot(), b.centre(), kTol * glm::length(start.position - b.centre()));
  EXPECT_NEAR(rig.pivot_distance(), glm::length(start.position - b.centre()), kTol * rig.pivot_distance());
}

TEST(CameraRig, PivotIsViewRayPointClosestToCentre) {
  Camera start;  // looking down -Z, passing the centre (3, 1, 3) at a side
  start.position = {0.0f, 0.0f, 10.0f};
  CameraRig rig(start, test_box());
  expect_near(rig.pivot(), {0.0f, 0.0f, 3.0f}, kTol * 10.0f);
  EXPECT_NEAR(rig.pivot_distance(), 7.0f, kTol * 7.0f);
}

TEST(CameraRig, PivotOfCameraLookingAwayOrAtCentreIsSceneScaleAhead) {
  Camera away;  // the centre (3, 1, 3) is behind
  away.position = {3.0f, 1.0f, -5.0f};
  Camera inside;  // standing at the centre
  inside.position = {3.0f, 1.0f, 3.0f};
  for (const Camera& start : {away, inside}) {
    CameraRig rig(start, test_box());
    EXPECT_FLOAT_EQ(rig.pivot_distance(), rig.scene_scale());
    expect_near(rig.pivot(), start.position + start.forward * rig.scene_scale(), kTol);
    expect_valid(rig);
  }
}

TEST(CameraRig, SceneScaleIsDiagonalOrOne) {
  Camera start;
  EXPECT_FLOAT_EQ(CameraRig(start, test_box()).scene_scale(), 6.0f);
  EXPECT_EQ(CameraRig(start, Bounds{}).scene_scale(), 1.0f);
  EXPECT_EQ(CameraRig(start, box({2, 3, 4}, {2, 3, 4})).scene_scale(), 1.0f);
  expect_valid(CameraRig(start, Bounds{}));
}

// ---- orientation ------------------------------------------------------------------

TEST(CameraRig, PitchClampStopsShortOfStraightUpAndDown) {
  for (bool orbiting : {true, false}) {
    SCOPED_TRACE(orbiting ? "orbit" : "look");
    CameraRig rig(frame_camera(test_box()), test_box());
    glm::vec3 heading = flat_dir(rig.camera().forward);
    auto pitch = [&](float p) { orbiting ? rig.orbit(0.0f, p) : rig.look(0.0f, p); };
    for (float p : {3.0f, -6.0f, 100.0f, -100.0f}) {
      pitch(p);
      const Camera& c = rig.camera();
      float to_pole = angle_between(c.forward, p > 0 ? kY : -kY);
      EXPECT_GE(to_pole, CameraRig::kMinPoleAngle * 0.99f) << p;
      EXPECT_LE(to_pole, CameraRig::kMinPoleAngle * 1.01f) << p;  // reached the clamp
      EXPECT_GT(glm::dot(flat_dir(c.forward), heading), 0.999f) << "flipped over the pole, pitch " << p;
      expect_valid(rig);
      expect_no_roll(c);
    }
    for (int i = 0; i < 500; ++i) pitch(0.01f);  // creeping up to the pole
    EXPECT_GE(angle_between(rig.camera().forward, kY), CameraRig::kMinPoleAngle * 0.99f);
    EXPECT_GT(glm::dot(flat_dir(rig.camera().forward), heading), 0.999f);
    expect_valid(rig);
    expect_no_roll(rig.camera());
  }
}

TEST(CameraRig, TopViewYawsAboutViewAxis) {
  Camera start = top_view();
  CameraRig rig(start, box({-1, -1, -1}, {1, 1, 1}));
  expect_near(rig.pivot(), glm::vec3(0.0f), kTol * 10.0f);
  rig.orbit(0.3f, 0.0f);
  expect_valid(rig);
  expect_near(rig.camera().forward, -kY, kTol);
  expect_near(rig.camera().up, rotate_y(start.up, 0.3f), kTol);
  expect_near(rig.camera().position, start.position, kTol * 10.0f);
  rig.look(-0.5f, 0.0f);
  expect_valid(rig);
  expect_near(rig.camera().forward, -kY, kTol);
  expect_near(rig.camera().up, rotate_y(start.up, -0.2f), kTol);
  // Inside the clamp, pitching keeps the horizontal direction of up, and
  // forward tilts towards it.
  glm::vec3 up_dir = flat_dir(rig.camera().up);
  rig.look(0.0f, 0.005f);
  expect_valid(rig);
  expect_near(flat_dir(rig.camera().up), up_dir, kTol);
  EXPECT_GT(glm::dot(rig.camera().forward, up_dir), 0.0f);
  // Pitching down again goes no further than where it already is (inside
  // the clamp), no NaN.
  glm::vec3 tilted = rig.camera().forward;
  rig.orbit(0.0f, -1.0f);
  expect_valid(rig);
  expect_near(rig.camera().forward, tilted, kTol);
  // Pitching up leaves the clamp zone into a normal, roll-free view.
  rig.orbit(0.0f, 0.5f);
  expect_valid(rig);
  expect_no_roll(rig.camera());
  expect_near(flat_dir(rig.camera().forward), up_dir, kTol);
}

TEST(CameraRig, StraightUpStartCameraWorks) {
  Camera start;
  start.forward = kY;
  start.up = {0.0f, 0.0f, 1.0f};
  CameraRig rig(start, box({-1, 5, -1}, {1, 7, 1}));
  rig.orbit(1.0f, 0.0f);
  expect_valid(rig);
  expect_near(rig.camera().forward, kY, kTol);
  rig.orbit(0.0f, -0.5f);  // down from looking up
  expect_valid(rig);
  expect_no_roll(rig.camera());
}

TEST(CameraRig, RandomOperationsKeepOrthonormalAndRollFree) {
  Camera looking_up = frame_camera(test_box());
  looking_up.forward = glm::normalize(glm::vec3(0.001f, 1.0f, 0.0f));
  looking_up.up = glm::normalize(glm::cross(glm::cross(looking_up.forward, kY), looking_up.forward));
  std::vector<Camera> starts = {frame_camera(test_box()), top_view(), rolled(frame_camera(test_box()), 0.5f),
                                looking_up};
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (size_t k = 0; k < starts.size(); ++k) {
    CameraRig rig(starts[k], test_box());
    for (int i = 0; i < 400; ++i) {
      SCOPED_TRACE("start " + std::to_string(k) + ", step " + std::to_string(i));
      int op = int(rng() % 6);
      glm::vec3 up_dir = flat_dir(rig.camera().up);
      float yaw = 2.0f * u(rng), pitch = rng() % 3 == 0 ? 0.0f : 2.0f * u(rng);
      switch (op) {
        case 0: rig.orbit(yaw, pitch); break;
        case 1: rig.look(yaw, pitch); break;
        case 2: rig.pan(u(rng), u(rng)); break;
        case 3: rig.zoom(10.0f * u(rng)); break;
        case 4: rig.fly({u(rng), u(rng), u(rng)}, 0.1f, rng() % 2); break;
        case 5: rig.frame(test_box(), 2.0f + u(rng)); break;
      }
      expect_valid(rig);
      if (op <= 1) {
        const Camera& c = rig.camera();
        if (angle_between(c.forward, kY) > CameraRig::kMinPoleAngle * 1.001f &&
            angle_between(c.forward, -kY) > CameraRig::kMinPoleAngle * 1.001f)
          expect_no_roll(c);
        else if (pitch == 0.0f)
          expect_near(flat_dir(c.up), rotate_y(up_dir, yaw), 1e-4f);
      }
      if (testing::Test::HasFailure()) return;
    }
  }
}

TEST(CameraRig, OrbitAndLookRemoveRoll) {
  CameraRig rig(rolled(frame_camera(test_box()), 0.4f), test_box());
  rig.orbit(0.1f, 0.05f);
  expect_valid(rig);
  expect_no_roll(rig.camera());
  CameraRig rig2(rolled(frame_camera(test_box()), -0.4f), test_box());
  rig2.look(0.0f, 0.05f);
  expect_valid(rig2);
  expect_no_roll(rig2.camera());
}

// ---- orbit, zoom, pan, fly, look ---------------------------------------------------

TEST(CameraRig, OrbitKeepsPivotAndDistance) {
  CameraRig rig(frame_camera(test_box()), test_box());
  glm::vec3 pivot = rig.pivot();
  float distance = glm::length(rig.camera().position - pivot);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  for (int i = 0; i < 200; ++i) {
    rig.orbit(u(rng), u(rng));
    EXPECT_EQ(rig.pivot(), pivot);
    EXPECT_NEAR(glm::length(rig.camera().position - pivot), distance, kTol * distance);
    expect_near(rig.pivot(), rig.camera().position + rig.camera().forward * distance, kTol * distance);
  }
}

TEST(CameraRig, OrbitYawThenMinusYawReturns) {
  for (const Camera& start : {frame_camera(test_box()), top_view()}) {
    CameraRig rig(start, test_box());
    rig.orbit(0.8f, 0.0f);
    ASSERT_GT(glm::length(rig.camera().up - start.up), 0.1f);  // it moved
    rig.orbit(-0.8f, 0.0f);
    expect_same_camera(rig.camera(), start, rig.pivot_distance());
  }
}

TEST(CameraRig, FourQuarterTurnsReturnToStart) {
  Camera start = frame_camera(test_box());
  CameraRig rig(start, test_box());
  glm::vec3 positions[4];
  for (glm::vec3& p : positions) {
    rig.orbit(0.5f * kPi, 0.0f);
    p = rig.camera().position;
  }
  EXPECT_GT(glm::length(positions[1] - start.position), rig.pivot_distance());  // halfway: far from the start
  expect_same_camera(rig.camera(), start, rig.pivot_distance());
}

TEST(CameraRig, ZoomKeepsPivotAndDirection) {
  Camera start = frame_camera(test_box());
  CameraRig rig(start, test_box());
  glm::vec3 pivot = rig.pivot();
  float distance = rig.pivot_distance();
  rig.zoom(2.0f);
  EXPECT_EQ(rig.pivot(), pivot);
  EXPECT_EQ(rig.camera().forward, start.forward);
  EXPECT_EQ(rig.camera().up, start.up);
  EXPECT_NEAR(rig.pivot_distance(), distance * 0.85f * 0.85f, kTol * distance);
  expect_valid(rig);
}

TEST(CameraRig, ZoomInThenOutRestoresDistance) {
  CameraRig rig(frame_camera(test_box()), test_box());
  Camera start = rig.camera();
  float distance = rig.pivot_distance();
  for (float steps : {1.0f, 7.5f, -3.0f}) {
    rig.zoom(steps);
    EXPECT_NE(rig.pivot_distance(), distance);
    rig.zoom(-steps);
    EXPECT_NEAR(rig.pivot_distance(), distance, kTol * distance);
    expect_same_camera(rig.camera(), start, distance);
  }
}

TEST(CameraRig, ZoomIsClampedAndNeverReachesPivot) {
  CameraRig rig(frame_camera(test_box()), test_box());
  for (int i = 0; i < 1000; ++i) rig.zoom(10.0f);
  EXPECT_FLOAT_EQ(rig.pivot_distance(), 1e-4f * rig.scene_scale());
  EXPECT_GT(glm::length(rig.camera().position - rig.pivot()), 0.0f);
  expect_valid(rig);
  rig.zoom(1e9f);
  expect_valid(rig);
  rig.zoom(-1e9f);
  EXPECT_FLOAT_EQ(rig.pivot_distance(), 1e3f * rig.scene_scale());
  expect_valid(rig);
}

TEST(CameraRig, PanMovesCameraAndPivotTogetherInViewPlane) {
  CameraRig rig(frame_camera(test_box()), test_box());
  Camera before = rig.camera();
  glm::vec3 pivot = rig.pivot();
  rig.pan(0.3f, -0.7f);
  glm::vec3 moved = rig.camera().position - before.position;
  EXPECT_GT(glm::length(moved), 0.1f);
  expect_near(rig.pivot() - pivot, moved, kTol * rig.pivot_distance());
  EXPECT_NEAR(glm::dot(moved, before.forward), 0.0f, kTol * rig.pivot_distance());
  EXPECT_EQ(rig.camera().forward, before.forward);
  expect_valid(rig);
}

TEST(CameraRig, PanOneMovesOneViewHeight) {
  CameraRig rig(frame_camera(test_box(), 0.9f), test_box());
  const Camera start = rig.camera();
  float d = rig.pivot_distance();
  float height = 2.0f * d * std::tan(0.5f * start.yfov);
  glm::vec3 right = glm::normalize(glm::cross(start.forward, start.up));
  rig.pan(1.0f, 0.0f);
  expect_near(rig.camera().position - start.position, right * height, kTol * d);
  rig.pan(-1.0f, 1.0f);
  expect_near(rig.camera().position - start.position, start.up * height, kTol * d);
}

TEST(CameraRig, FlySpeedScalesWithSceneAndFast) {
  Camera start;
  start.position = {0.0f, 0.0f, 50.0f};
  for (float size : {1.0f, 10.0f}) {
    Bounds b = box(glm::vec3(0.0f), glm::vec3(size, 0.0f, 0.0f));  // diagonal = size
    CameraRig slow(start, b), fast(start, b);
    slow.fly({0.0f, 0.0f, 1.0f}, 2.0f, false);
    fast.fly({0.0f, 0.0f, 1.0f}, 2.0f, true);
    EXPECT_NEAR(glm::length(slow.camera().position - start.position), 0.5f * size * 2.0f, kTol * 50.0f);
    EXPECT_NEAR(glm::length(fast.camera().position - start.position), 5.0f * 0.5f * size * 2.0f, kTol * 50.0f);
  }
}

TEST(CameraRig, FlyMovesAlongRightWorldUpAndForward) {
  Camera start = frame_camera(test_box());  // looks slightly down, so camera up != world up
  glm::vec3 right = glm::normalize(glm::cross(start.forward, start.up));
  float step = 0.5f * 6.0f * 0.25f;  // speed * scene scale * seconds
  std::pair<glm::vec3, glm::vec3> cases[] = {
      {{1, 0, 0}, right}, {{0, 1, 0}, kY}, {{0, 0, 1}, start.forward}, {{0, 0, -1}, -start.forward}};
  for (auto [move, direction] : cases) {
    CameraRig rig(start, test_box());
    glm::vec3 pivot = rig.pivot();
    rig.fly(move, 0.25f, false);
    expect_near(rig.camera().position - start.position, direction * step, kTol * 10.0f);
    expect_near(rig.pivot() - pivot, direction * step, kTol * 10.0f);
    EXPECT_EQ(rig.camera().forward, start.forward);
    EXPECT_EQ(rig.camera().up, start.up);
  }
  CameraRig diagonal(start, test_box());  // a diagonal is no faster
  diagonal.fly({1, 0, 1}, 0.25f, false);
  EXPECT_NEAR(glm::length(diagonal.camera().position - start.position), step, kTol * 10.0f);
}

TEST(CameraRig, LookTurnsAboutPositionAndKeepsPivotInFront) {
  CameraRig rig(frame_camera(test_box()), test_box());
  Camera start = rig.camera();
  float distance = rig.pivot_distance();
  rig.look(0.4f, 0.2f);
  EXPECT_EQ(rig.camera().position, start.position);
  EXPECT_GT(angle_between(rig.camera().forward, start.forward), 0.3f);
  EXPECT_EQ(rig.pivot_distance(), distance);
  expect_near(rig.pivot(), start.position + rig.camera().forward * distance, kTol * distance);
  expect_valid(rig);
  expect_no_roll(rig.camera());
}

// ---- frame ---------------------------------------------------------------------------

TEST(CameraRig, FrameFitsBoundingSphereInBothFovs) {
  Bounds b = test_box();
  float radius = 0.5f * glm::length(b.extent());
  for (float aspect : {0.25f, 1.0f, 4.0f}) {
    SCOPED_TRACE("aspect " + std::to_string(aspect));
    CameraRig rig(frame_camera(box({-10, -10, -10}, {-9, -9, -9}), 0.8f), Bounds{});
    rig.orbit(0.7f, 0.3f);
    Camera before = rig.camera();
    rig.frame(b, aspect);
    const Camera& c = rig.camera();
    EXPECT_EQ(c.forward, before.forward);
    EXPECT_EQ(c.up, before.up);
    expect_near(rig.pivot(), b.centre(), kTol);
    expect_near(c.position + c.forward * rig.pivot_distance(), b.centre(), kTol * rig.pivot_distance());
    // The sphere's tangent from the camera makes the angle asin(r / d) with
    // the view axis, up/down and left/right alike (the sphere is centred on it).
    float tangent = std::asin(radius / glm::length(b.centre() - c.position));
    float half_y = 0.5f * c.yfov;
    float half_x = std::atan(aspect * std::tan(half_y));
    EXPECT_LE(tangent, half_y);
    EXPECT_LE(tangent, half_x);
    EXPECT_GE(tangent, 0.9f * std::min(half_x, half_y));  // and not far off: a 1.05 margin
    expect_valid(rig);
  }
}

TEST(CameraRig, FramePointAndEmptyBounds) {
  Camera start = frame_camera(test_box());
  for (bool empty : {false, true}) {
    SCOPED_TRACE(empty ? "empty" : "point");
    CameraRig rig(start, test_box());
    glm::vec3 point = empty ? glm::vec3(0.0f) : glm::vec3(2.0f, -3.0f, 4.0f);
    rig.frame(empty ? Bounds{} : box(point, point), 1.5f);
    expect_valid(rig);
    expect_near(rig.pivot(), point, kTol);
    EXPECT_EQ(rig.camera().forward, start.forward);
    expect_near(rig.camera().position + rig.camera().forward * rig.pivot_distance(), point, 1e-4f);
  }
}

TEST(CameraRig, FrameTreatsBadAspectAsOne) {
  CameraRig square(frame_camera(test_box()), test_box());
  square.frame(test_box(), 1.0f);
  float bad_aspects[] = {0.0f, -2.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                         -std::numeric_limits<float>::infinity()};
  for (float aspect : bad_aspects) {
    CameraRig rig(frame_camera(test_box()), test_box());
    rig.frame(test_box(), aspect);
    expect_valid(rig);
    EXPECT_TRUE(same_bits(rig.camera(), square.camera())) << aspect;
  }
}

// ---- version -----------------------------------------------------------------------------

TEST(CameraRig, VersionMovesWithEveryChange) {
  CameraRig rig(frame_camera(test_box()), test_box());
  uint64_t v = rig.version();
  EXPECT_FALSE(rig.changed_since(v));
  auto changes = [&](auto op) {
    uint64_t before = rig.version();
    op();
    return rig.changed_since(before);
  };
  EXPECT_TRUE(changes([&] { rig.orbit(0.1f, 0.0f); }));
  EXPECT_TRUE(changes([&] { rig.look(0.0f, 0.1f); }));
  EXPECT_TRUE(changes([&] { rig.pan(0.1f, 0.0f); }));
  EXPECT_TRUE(changes([&] { rig.zoom(1.0f); }));
  EXPECT_TRUE(changes([&] { rig.fly({0, 0, 1}, 0.1f, false); }));
  EXPECT_TRUE(changes([&] { rig.frame(test_box(), 1.0f); }));
  EXPECT_TRUE(changes([&] { rig.reset(); }));
  EXPECT_TRUE(rig.changed_since(v));
  // Calls that change nothing leave the version alone.
  EXPECT_FALSE(changes([&] { rig.reset(); }));
  EXPECT_FALSE(changes([&] { rig.orbit(0.0f, 0.0f); }));
  EXPECT_FALSE(changes([&] { rig.pan(0.0f, 0.0f); }));
  EXPECT_FALSE(changes([&] { rig.zoom(0.0f); }));
  EXPECT_FALSE(changes([&] { rig.fly({0, 0, 0}, 1.0f, true); }));
  for (int i = 0; i < 1000; ++i) rig.zoom(10.0f);
  EXPECT_FALSE(changes([&] { rig.zoom(10.0f); }));  // at the clamp
}

TEST(CameraRig, NonFiniteInputsChangeNothing) {
  CameraRig rig(frame_camera(test_box()), test_box());
  Camera start = rig.camera();
  uint64_t v = rig.version();
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  rig.orbit(nan, 0.0f);
  rig.orbit(0.0f, inf);
  rig.look(inf, nan);
  rig.pan(nan, 1.0f);
  rig.zoom(nan);
  rig.zoom(inf);
  rig.fly({nan, 0, 0}, 1.0f, false);
  rig.fly({1, 0, 0}, inf, false);
  EXPECT_TRUE(same_bits(rig.camera(), start));
  EXPECT_FALSE(rig.changed_since(v));
}

}  // namespace
}  // namespace vkrt
