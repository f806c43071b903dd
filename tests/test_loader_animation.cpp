// Issue 23, item 4 (the host's part): glTF animations evaluated at one
// instant (`--time T`, scene/gltf_animation.hpp): node translation,
// rotation, scale and morph weights by STEP, LINEAR and CUBICSPLINE, times
// outside a sampler's range clamped, channels of different lengths, the
// shorter arc between quaternions of opposite signs; the posed triangle
// against the pose worked out by hand, in double, per vertex.
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "io/binary_files.hpp"
#include "scene/deformation.hpp"
#include "test_loader_doc.hpp"
#include "test_support.hpp"

namespace loader_test {
namespace {

vkrt::GltfLoadOptions at(double t, const std::string& animation = "") {
  vkrt::GltfLoadOptions o;
  o.time = t;
  o.animation = animation;
  return o;
}

class LoaderAnimation : public LoaderTest {
 protected:
  vkrt::Scene pose(AnimatedDoc& a, double t, const std::string& which = "") {
    return vkrt::load_gltf(write("anim.gltf", a.text()), at(t, which));
  }
  // Every corner of the posed triangle equals `m` applied to kTri in double, rounded to float.
  static void expect_pose(const vkrt::Scene& s, const glm::dmat4& m, const std::string& what) {
    ASSERT_EQ(s.positions.size(), 3u) << what;
    for (size_t i = 0; i < 3; ++i) {
      const glm::dvec3 want = glm::dvec3(m * glm::dvec4(glm::dvec3(kTri[i]), 1.0));
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(s.positions[i][c], want[c], 4 * std::numeric_limits<float>::epsilon() * std::max(1.0, std::abs(want[c])))
            << what << " corner " << i << " axis " << c;
    }
  }
};

glm::dmat4 translate(glm::dvec3 t) { return glm::translate(glm::dmat4(1.0), t); }

TEST_F(LoaderAnimation, LinearTranslationBetweenKeysAndClampedOutside) {
  AnimatedDoc a;
  a.channel(a.sampler({1.0f, 3.0f}, a.vec3s({{0, 0, 0}, {4, 2, 0}})), "translation");
  expect_pose(pose(a, 2.0), translate({2, 1, 0}), "halfway");
  expect_pose(pose(a, 2.5), translate({3, 1.5, 0}), "three quarters");
  expect_pose(pose(a, -5.0), translate({0, 0, 0}), "before the first key");
  expect_pose(pose(a, 1e6), translate({4, 2, 0}), "after the last key");
  // Without --time the nodes are as the file gives them, and the note says the animation is not played.
  const vkrt::Scene rest = vkrt::load_gltf(write("anim.gltf", a.text()));
  expect_pose(rest, glm::dmat4(1.0), "rest");
  EXPECT_TRUE(has(rest.ignored_features, "1 animation: not played"));
  const vkrt::Scene posed = pose(a, 2.0);
  EXPECT_TRUE(has(posed.ignored_features, "animation 0 'move' (1 to 3 s) at 2 s: 1 channel: its node transforms and "
                                          "morph weights applied"))
      << (posed.ignored_features.empty() ? "" : posed.ignored_features[0]);
}

// A file whose animation moves instances only (Deformation::rigid): under
// --instances auto its instances are kept for the commands that play it
// (a deformation asked for: vkrt view, bench --animation), one matrix slot
// per instance, though no mesh is drawn twice; a still load (render,
// trace) stays one level.
TEST_F(LoaderAnimation, RigidMotionKeepsInstancesForTheCommandsThatPlayIt) {
  AnimatedDoc a;
  a.channel(a.sampler({1.0f, 3.0f}, a.vec3s({{0, 0, 0}, {4, 2, 0}})), "translation");
  const std::string path = write("anim.gltf", a.text());
  vkrt::GltfLoadOptions still;
  still.instances = vkrt::InstancesMode::Auto;
  EXPECT_FALSE(vkrt::load_gltf(path, still).instances) << "one mesh drawn once, nothing played";
  vkrt::GltfLoadOptions play = still;
  play.deformation = true;
  const vkrt::Scene played = vkrt::load_gltf(path, play);
  ASSERT_TRUE(played.instances);
  ASSERT_TRUE(played.deformation);
  EXPECT_TRUE(played.deformation->rigid());
  EXPECT_EQ(played.deformation->instance_slots, std::vector<uint32_t>{0u});
  EXPECT_EQ(played.instances->instances.size(), 1u);
  // The slot's matrix at a time is the instance's transform there.
  const vkrt::DeformPose p = played.deformation->pose_at(2.0);
  EXPECT_EQ(p.matrices[0], translate({2, 1, 0}));
}

TEST_F(LoaderAnimation, StepHoldsTheLastKey) {
  AnimatedDoc a;
  a.channel(a.sampler({0.0f, 1.0f, 2.0f}, a.vec3s({{1, 0, 0}, {2, 0, 0}, {3, 0, 0}}), "STEP"), "translation");
  expect_pose(pose(a, 0.99), translate({1, 0, 0}), "before key 1");
  expect_pose(pose(a, 1.0), translate({2, 0, 0}), "at key 1");
  expect_pose(pose(a, 1.7), translate({2, 0, 0}), "after key 1");
  expect_pose(pose(a, 2.5), translate({3, 0, 0}), "after the last");
}

// Appendix C: p(s) = (2s^3 - 3s^2 + 1) v0 + td (s^3 - 2s^2 + s) b0 + (-2s^3 + 3s^2) v1 + td (s^3 - s^2) a1.
TEST_F(LoaderAnimation, CubicSplineTangentsAreScaledByTheInterval) {
  AnimatedDoc a;
  // Keys at 0 and 2 (td = 2): (in-tangent, value, out-tangent) per key.
  const std::vector<vec3> out = {{9, 9, 9}, {0, 0, 0}, {1, 0, 0}, {0, 3, 0}, {1, 1, 0}, {9, 9, 9}};
  a.channel(a.sampler({0.0f, 2.0f}, a.vec3s(out), "CUBICSPLINE"), "translation");
  for (double t : {0.5, 1.0, 1.5}) {
    const double s = t / 2.0, td = 2.0, s2 = s * s, s3 = s2 * s;
    const glm::dvec3 v0(0, 0, 0), b0(1, 0, 0), v1(1, 1, 0), a1(0, 3, 0);
    const glm::dvec3 p = (2 * s3 - 3 * s2 + 1) * v0 + td * (s3 - 2 * s2 + s) * b0 + (-2 * s3 + 3 * s2) * v1 +
                         td * (s3 - s2) * a1;
    expect_pose(pose(a, t), translate(p), "t = " + std::to_string(t));
  }
  expect_pose(pose(a, 3.0), translate({1, 1, 0}), "after: the last value, not a tangent");
}

// Quaternions q and -q are one rotation; the slerp takes the shorter arc,
// so keys of opposite sign turn by 90 degrees, not 270.
TEST_F(LoaderAnimation, RotationTakesTheShorterArcAcrossASignFlip) {
  AnimatedDoc a;
  const double h = std::sqrt(0.5);
  // 0 degrees, then 90 degrees about z written with a negative w (the same rotation as +w).
  const std::vector<vec4> q = {{0, 0, 0, 1}, {0, 0, float(-h), float(-h)}};
  a.channel(a.sampler({0.0f, 1.0f}, a.d.vec4s(q)), "rotation");
  const glm::dquat half = glm::angleAxis(glm::radians(45.0), glm::dvec3(0, 0, 1));
  expect_pose(pose(a, 0.5), glm::mat4_cast(half), "halfway: 45 degrees");
}

// Each channel keeps its own timeline: a scale that ends early holds its
// last value while the translation goes on.
TEST_F(LoaderAnimation, ChannelsOfDifferentLengthsAndScale) {
  AnimatedDoc a;
  a.channel(a.sampler({0.0f, 4.0f}, a.vec3s({{0, 0, 0}, {8, 0, 0}})), "translation");
  a.channel(a.sampler({0.0f, 1.0f}, a.vec3s({{1, 1, 1}, {2, 3, 1}})), "scale");
  const glm::dmat4 at3 = translate({6, 0, 0}) * glm::scale(glm::dmat4(1.0), glm::dvec3(2, 3, 1));
  expect_pose(pose(a, 3.0), at3, "the scale has ended, the translation not");
  const glm::dmat4 at05 = translate({1, 0, 0}) * glm::scale(glm::dmat4(1.0), glm::dvec3(1.5, 2, 1));
  expect_pose(pose(a, 0.5), at05, "both running");
}

// Morph weights: one per target, interpolated, applied to POSITION targets.
TEST_F(LoaderAnimation, MorphWeightsAreAnimated) {
  AnimatedDoc a;
  json& prim = a.d.j["meshes"][0]["primitives"][0];
  prim["targets"] = {{{"POSITION", a.vec3s({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}})}}};
  a.channel(a.sampler({0.0f, 1.0f}, a.scalars({0.0f, 1.0f})), "weights");
  expect_pose(pose(a, 0.25), translate({0, 0, 0.25}), "a quarter of the target");
}

TEST_F(LoaderAnimation, ChoosingAndRefusing) {
  AnimatedDoc a;
  a.channel(a.sampler({0.0f, 1.0f}, a.vec3s({{0, 0, 0}, {1, 0, 0}})), "translation");
  expect_pose(pose(a, 1.0, "move"), translate({1, 0, 0}), "by name");
  expect_pose(pose(a, 1.0, "0"), translate({1, 0, 0}), "by index");
  const std::string path = write("anim.gltf", a.text());
  expect_error(path, "--animation 'walk': no animation has that name (the file has 0 'move'; or give all)", at(0, "walk"));
  expect_error(path, "--animation 3: the file has 1 animations", at(0, "3"));
  // Times that do not increase, too few outputs, a node with a matrix, and a file without animations.
  AnimatedDoc back;
  back.channel(back.sampler({1.0f, 0.5f}, back.vec3s({{0, 0, 0}, {1, 0, 0}})), "translation");
  expect_error(write("back.gltf", back.text()), "input time 1 (0.500000) is not finite or does not increase", at(0));
  AnimatedDoc few;
  few.channel(few.sampler({0.0f, 1.0f}, few.vec3s({{0, 0, 0}, {1, 0, 0}}), "CUBICSPLINE"), "translation");
  expect_error(write("few.gltf", few.text()), "has 2 values for 2 keys, expected 6 (in-tangent, value and out-tangent", at(0));
  AnimatedDoc matrix;
  matrix.d.j["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  matrix.channel(matrix.sampler({0.0f, 1.0f}, matrix.vec3s({{0, 0, 0}, {1, 0, 0}})), "translation");
  expect_error(write("matrix.gltf", matrix.text()), "which has a matrix", at(0));
  Doc plain;
  plain.triangle_mesh(plain.positions(kTri));
  expect_error(write("plain.gltf", plain.text()), "--time: the file has no animation", at(0));
}

// --animation all: every animation at once, each on its own keys; where two
// animate one target, the later one's channel wins.
TEST_F(LoaderAnimation, AllPlaysEveryAnimationAtOnce) {
  AnimatedDoc a;  // animation 0 moves node 0 in x
  a.channel(a.sampler({0.0f, 1.0f}, a.vec3s({{0, 0, 0}, {1, 0, 0}})), "translation");
  a.d.j["animations"] = json::array({a.anim});
  json second = {{"name", "lift"}, {"samplers", json::array()}, {"channels", json::array()}};
  const int t = a.times({0.0f, 4.0f});
  second["samplers"].push_back({{"input", t}, {"output", a.d.positions({{1, 1, 1}, {1, 1, 1}})}});
  second["channels"].push_back({{"sampler", 0}, {"target", {{"node", 0}, {"path", "scale"}}}});
  a.d.j["animations"].push_back(second);
  const vkrt::Scene s = vkrt::load_gltf(write("two.gltf", a.d.text()), at(0.5, "all"));
  expect_pose(s, translate({0.5, 0, 0}), "both at 0.5 s (the second's scale is 1)");
  EXPECT_TRUE(has(s.ignored_features,
                  "all 2 animations (0 to 4 s) at 0.5 s: 2 channels: its node transforms and morph weights applied"))
      << (s.ignored_features.empty() ? "" : s.ignored_features[0]);
  for (const std::string& note : s.ignored_features) EXPECT_EQ(note.find("not the other"), std::string::npos) << note;
}

// Through the command line: --time poses what every command loads
// (export-triangles writes the posed triangles), --animation needs --time,
// and a format without animations refuses --time.
TEST_F(LoaderAnimation, TimeOnTheCommandLine) {
  AnimatedDoc a;
  a.channel(a.sampler({0.0f, 2.0f}, a.vec3s({{0, 0, 0}, {2, 4, 6}})), "translation");
  const std::string scene = write("anim.gltf", a.text()), out = (dir_ / "t.bin").string();
  auto r = vkrt::test::run_vkrt("export-triangles " + scene + " " + out + " --time 1 --animation move");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("note: animation 0 'move' (0 to 2 s) at 1 s: 1 channel"), std::string::npos) << r.output;
  const std::vector<vec3> posed = vkrt::read_triangles(out);
  ASSERT_EQ(posed.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(posed[i], kTri[i] + vec3(1, 2, 3)) << i;
  r = vkrt::test::run_vkrt("export-triangles " + scene + " " + out + " --animation move");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--animation chooses what --time (or render's --frames) poses: give --time too"), std::string::npos) << r.output;
  const std::string obj = write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  r = vkrt::test::run_vkrt("export-triangles " + obj + " " + out + " --time 1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(obj + ": --time poses a glTF file's animation; this file has none"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace loader_test
