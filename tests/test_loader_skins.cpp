// Issue 23, item 4 (skins, the host's reference): glTF 2.0 §3.7.3 skins
// posed in double at load (at the nodes' transforms, or at `--time T`):
// joint matrix = the joint's global transform times its inverse bind
// matrix, the skinned node's own transform ignored, JOINTS_0/WEIGHTS_0 and
// a second set, weights divided by their sum, normals by the inverse
// transpose, morph targets before the skin, two skins sharing joints.
// Each vertex against the pose worked out here from the joints' matrices.
#include <algorithm>
#include <cfloat>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "test_loader_doc.hpp"
#include "test_support.hpp"

namespace loader_test {
namespace {

std::string str(glm::vec3 v) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
  return b;
}

// A float unit in the last place of the vertex's magnitude: the largest of
// its components and of the terms summed into it (|M| |p|, `terms`). The
// pose is computed in double and rounded to float once, so any two double
// evaluations, whatever the order of their sums (which differ by ~1e-16 of
// the terms), round within one of these of each other; a vertex that lands
// on the origin by cancellation is as exact as its terms.
double vertex_ulp(glm::dvec3 v, double terms) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z), terms, double(FLT_MIN)});
  return std::ldexp(1.0, std::ilogb(m) - 23);
}

// `got` within one ulp of the vertex's magnitude of the double pose `want`;
// `terms`: the largest |M| |p| of its joints (3 when not given: the arm's
// joints move points of magnitude up to 2 by translations of 1).
::testing::AssertionResult near_pose(glm::vec3 got, glm::dvec3 want, double terms = 3.0) {
  const double d = std::max({std::abs(got.x - want.x), std::abs(got.y - want.y), std::abs(got.z - want.z)});
  if (d <= vertex_ulp(want, terms)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << str(got) << ", want " << str(glm::vec3(want)) << " (off by " << d
                                       << ", more than the vertex's ulp " << vertex_ulp(want, terms) << ")";
}

using glm::dmat4;
using glm::dvec3;

// An arm of two quads along +x (x = 0, 1, 2; y = 0, 1), skinned to joint
// node 0 at the origin and its child, joint node 1 at x = 1; the mesh on
// node 2, translated by 100 (which a skinned mesh ignores). Weights per
// column: x = 0 all joint 0, x = 1 half each, x = 2 all joint 1.
struct SkinnedDoc {
  Doc d;
  json anim = {{"name", "bend"}, {"samplers", json::array()}, {"channels", json::array()}};
  std::vector<vec3> rest = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  std::vector<uint8_t> joints = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  std::vector<vec4> weights = {{1, 0, 0, 0}, {1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}, {0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}};
  std::vector<uint8_t> indices = {0, 2, 1, 1, 2, 3, 2, 4, 3, 3, 4, 5};
  // The bind pose: joint 1's global is translate(1, 0, 0), so its inverse bind matrix is translate(-1, 0, 0).
  std::vector<dmat4> inverse_bind = {dmat4(1.0), glm::translate(dmat4(1.0), dvec3(-1, 0, 0))};

  // Writes the nodes, mesh and skin; `prim` gets extra attributes from the caller.
  json& build() {
    const int pos = d.positions(rest);
    const int j0 = d.ints(joints, kUByte, "VEC4", 4, false);
    const int w0 = d.vec4s(weights);
    json prim = {{"attributes", {{"POSITION", pos}, {"JOINTS_0", j0}, {"WEIGHTS_0", w0}}},
                 {"indices", d.indices(indices)}};
    d.push("meshes", {{"primitives", {prim}}});
    d.push("nodes", {{"name", "root joint"}, {"children", {1}}});
    d.push("nodes", {{"name", "elbow"}, {"translation", {1, 0, 0}}});
    d.push("nodes", {{"name", "arm"}, {"mesh", 0}, {"skin", 0}, {"translation", {100, 0, 0}}});
    d.push("skins", {{"joints", {0, 1}}, {"inverseBindMatrices", matrices(inverse_bind)}});
    d.j["scenes"] = {{{"nodes", {0, 2}}}};
    return d.j["meshes"][0]["primitives"][0];
  }
  int matrices(const std::vector<dmat4>& m) {
    std::vector<float> f;
    for (const dmat4& x : m)
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) f.push_back(float(x[c][r]));
    return d.accessor(d.view(f), kFloat, m.size(), "MAT4");
  }
  // Joint 1 (the elbow) turned about +z: identity at t = 0, `degrees` at t = 1.
  void bend(float degrees) {
    const glm::quat q = glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1));
    const std::vector<float> t = {0.0f, 1.0f};
    const std::vector<vec4> r = {{0, 0, 0, 1}, {q.x, q.y, q.z, q.w}};
    anim["samplers"].push_back({{"input", d.accessor(d.view(t), kFloat, 2, "SCALAR")}, {"output", d.vec4s(r)}});
    anim["channels"].push_back({{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}});
    d.j["animations"] = json::array({anim});
  }
};

// The elbow's rotation at fraction `s` of the way to `degrees` about +z:
// the slerp from the identity to the quaternion the file holds (floats),
// evaluated in double.
dmat4 elbow_rotation(float degrees, double s) {
  const glm::quat q = glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1));
  const glm::dquat file(double(q.w), double(q.x), double(q.y), double(q.z));
  return glm::mat4_cast(glm::slerp(glm::dquat(1, 0, 0, 0), glm::normalize(file), s));
}

// The joints' matrices with the elbow turned by `s` of `degrees` about +z.
std::vector<dmat4> joint_matrices(const SkinnedDoc& a, double s, float degrees = 90.0f) {
  const dmat4 elbow = glm::translate(dmat4(1.0), dvec3(1, 0, 0)) * elbow_rotation(degrees, s);
  return {dmat4(1.0) * a.inverse_bind[0], elbow * a.inverse_bind[1]};
}

// sum_k w_k M[j_k] p / sum_k w_k, from the arrays the document was written with.
dvec3 skinned(const SkinnedDoc& a, const std::vector<dmat4>& m, size_t v, dvec3 p) {
  dmat4 s(0.0);
  double sum = 0;
  for (int k = 0; k < 4; ++k) {
    const double w = a.weights[v][k];
    if (w == 0) continue;
    s += w * m[a.joints[4 * v + size_t(k)]];
    sum += w;
  }
  if (sum == 0) return p;
  return dvec3((s / sum) * glm::dvec4(p, 1.0));
}

class LoaderSkins : public LoaderTest {
 protected:
  vkrt::Scene load_at(const std::string& text, std::optional<double> t) {
    vkrt::GltfLoadOptions o;
    o.time = t;
    return vkrt::load_gltf(write("skin.gltf", text), o);
  }
  // Every corner equals the skinned rest vertex it came from, rounded once from double.
  static void expect_skinned(const vkrt::Scene& s, const SkinnedDoc& a, const std::vector<dmat4>& m,
                             const std::string& what) {
    ASSERT_EQ(s.positions.size(), a.indices.size()) << what;
    for (size_t c = 0; c < a.indices.size(); ++c) {
      const size_t v = a.indices[c];
      EXPECT_TRUE(near_pose(s.positions[c], skinned(a, m, v, dvec3(a.rest[v])))) << what << " corner " << c
                                                                                  << " (vertex " << v << ")";
    }
  }
};

TEST_F(LoaderSkins, JointsPoseTheMeshAndItsOwnNodeIsIgnored) {
  SkinnedDoc a;
  a.build();
  a.bend(90.0f);
  const std::string text = a.d.text();
  // Without --time: the joints as the file gives them (the bind pose): the
  // rest vertices, not moved by the mesh node's translation of 100.
  const vkrt::Scene rest = load_at(text, std::nullopt);
  expect_skinned(rest, a, joint_matrices(a, 0.0), "bind pose");
  EXPECT_EQ(rest.positions[0], glm::vec3(0, 0, 0));
  EXPECT_FALSE(has(rest.ignored_features, "skin")) << (rest.ignored_features.empty() ? "" : rest.ignored_features[0]);
  expect_skinned(load_at(text, 1.0), a, joint_matrices(a, 1.0), "elbow at 90 degrees");
  expect_skinned(load_at(text, 0.5), a, joint_matrices(a, 0.5), "elbow at 45 degrees (slerp)");
  // The tip (x = 2, all joint 1) at 90 degrees: (1, 1, 0), worked out by hand.
  const vkrt::Scene bent = load_at(text, 1.0);
  EXPECT_NEAR(bent.positions[7].x, 1.0f, 1e-6f);
  EXPECT_NEAR(bent.positions[7].y, 1.0f, 1e-6f);
}

TEST_F(LoaderSkins, SecondJointSetAddsItsWeights) {
  SkinnedDoc a;
  // Vertex 2 and 3 take joint 1 through the second set only: set 0 (joint 0, 0.25), set 1 (joint 1, 0.75).
  json& prim = a.build();
  std::vector<uint8_t> j1(24, 0);
  std::vector<vec4> w1(6, vec4(0));
  for (size_t v : {2u, 3u}) {
    a.weights[v] = {0.25f, 0, 0, 0};
    j1[4 * v] = 1;
    w1[v] = {0.75f, 0, 0, 0};
  }
  prim["attributes"]["WEIGHTS_0"] = a.d.vec4s(a.weights);
  prim["attributes"]["JOINTS_1"] = a.d.ints(j1, kUByte, "VEC4", 4, false);
  prim["attributes"]["WEIGHTS_1"] = a.d.vec4s(w1);
  a.bend(90.0f);
  const vkrt::Scene s = load_at(a.d.text(), 1.0);
  const std::vector<dmat4> m = joint_matrices(a, 1.0);
  const dmat4 blend = 0.25 * m[0] + 0.75 * m[1];
  for (size_t c = 0; c < a.indices.size(); ++c) {
    const size_t v = a.indices[c];
    if (v != 2 && v != 3) continue;
    EXPECT_TRUE(near_pose(s.positions[c], dvec3(blend * glm::dvec4(dvec3(a.rest[v]), 1.0)))) << "corner " << c;
  }
}

TEST_F(LoaderSkins, WeightsAreDividedByTheirSumAndZeroSumsKeepTheVertex) {
  SkinnedDoc a;
  json& prim = a.build();
  a.weights[2] = {2, 2, 0, 0};  // sums to 4: as (0.5, 0.5)
  a.weights[3] = {0.2f, 0.2f, 0, 0};  // sums to 0.4
  a.weights[4] = {0, 0, 0, 0};  // nothing: the vertex stays
  prim["attributes"]["WEIGHTS_0"] = a.d.vec4s(a.weights);
  a.bend(90.0f);
  const vkrt::Scene s = load_at(a.d.text(), 1.0);
  expect_skinned(s, a, joint_matrices(a, 1.0), "normalised weights");
  const std::vector<dmat4> m = joint_matrices(a, 1.0);
  EXPECT_TRUE(near_pose(s.positions[1], dvec3((0.5 * m[0] + 0.5 * m[1]) * glm::dvec4(1, 0, 0, 1))))
      << "vertex 2, weights (2, 2)";
  EXPECT_EQ(s.positions[7], glm::vec3(2, 0, 0)) << "vertex 4, weights 0: its rest position";
}

TEST_F(LoaderSkins, NormalsFollowTheInverseTranspose) {
  SkinnedDoc a;
  json& prim = a.build();
  const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0));
  prim["attributes"]["NORMAL"] = a.d.positions(std::vector<vec3>(6, n));
  // The root joint scaled non-uniformly: x by 2.
  a.d.j["nodes"][0]["scale"] = {2, 1, 1};
  const vkrt::Scene s = load_at(a.d.text(), std::nullopt);
  ASSERT_EQ(s.normals.size(), s.positions.size());
  // Vertex 0 (all joint 0, matrix scale(2, 1, 1)): the normal's x halves.
  const glm::vec3 want = glm::vec3(glm::normalize(dvec3(n.x / 2.0, n.y, n.z)));
  EXPECT_NEAR(glm::distance(s.normals[0], want), 0.0f, 1e-6f) << str(s.normals[0]);
  EXPECT_EQ(s.positions[2], glm::vec3(0, 1, 0));  // vertex 1: x = 0 stays under the scale
  EXPECT_EQ(s.positions[1], glm::vec3(2, 0, 0));  // vertex 2: both joints scale x by 2
}

TEST_F(LoaderSkins, TwoSkinsShareJointsWithTheirOwnInverseBindMatrices) {
  SkinnedDoc a;
  a.build();
  // A second skin over the same joints, bound with the elbow at x = 2, drawn by node 3.
  const std::vector<dmat4> other = {dmat4(1.0), glm::translate(dmat4(1.0), dvec3(-2, 0, 0))};
  a.d.push("skins", {{"joints", {0, 1}}, {"inverseBindMatrices", a.matrices(other)}});
  a.d.push("nodes", {{"mesh", 0}, {"skin", 1}});
  a.d.j["scenes"][0]["nodes"].push_back(3);
  a.bend(90.0f);
  const vkrt::Scene s = load_at(a.d.text(), 1.0);
  ASSERT_EQ(s.positions.size(), 2 * a.indices.size());
  const dmat4 elbow = glm::translate(dmat4(1.0), dvec3(1, 0, 0)) * elbow_rotation(90.0f, 1.0);
  const std::vector<dmat4> m2 = {dmat4(1.0), elbow * other[1]};
  for (size_t c = 0; c < a.indices.size(); ++c) {
    const size_t v = a.indices[c];
    EXPECT_TRUE(near_pose(s.positions[a.indices.size() + c], skinned(a, m2, v, dvec3(a.rest[v])))) << "corner " << c;
  }
  vkrt::Scene first = s;
  first.positions.resize(a.indices.size());
  expect_skinned(first, a, joint_matrices(a, 1.0), "the first skin");
}

TEST_F(LoaderSkins, MorphTargetsApplyBeforeTheSkin) {
  SkinnedDoc a;
  json& prim = a.build();
  prim["targets"] = {{{"POSITION", a.d.positions(std::vector<vec3>(6, vec3(0, 0, 1)))}}};
  a.d.j["meshes"][0]["weights"] = {0.5};
  a.bend(90.0f);
  const vkrt::Scene s = load_at(a.d.text(), 1.0);
  const std::vector<dmat4> m = joint_matrices(a, 1.0);
  for (size_t c = 0; c < a.indices.size(); ++c) {
    const size_t v = a.indices[c];
    EXPECT_TRUE(near_pose(s.positions[c], skinned(a, m, v, dvec3(a.rest[v]) + dvec3(0, 0, 0.5)))) << "corner " << c;
  }
}

// §5.28: inverseBindMatrices holds at least one matrix per joint; more are not an error (the extra unused).
TEST_F(LoaderSkins, ExtraInverseBindMatricesAreUnused) {
  SkinnedDoc a;
  a.build();
  a.d.j["skins"][0]["inverseBindMatrices"] = a.matrices({a.inverse_bind[0], a.inverse_bind[1], dmat4(7.0)});
  expect_skinned(load_at(a.d.text(), std::nullopt), a, joint_matrices(a, 0.0), "bind pose, a third matrix unused");
}

TEST_F(LoaderSkins, BadSkinsAreErrorsThatNameThem) {
  {
    SkinnedDoc a;
    a.joints[0] = 7;
    a.build();
    expect_error(a.d, "names joint 7, but skin 0 has 2 joints");
  }
  {
    SkinnedDoc a;
    a.build()["attributes"].erase("WEIGHTS_0");
    expect_error(a.d, "has no WEIGHTS_0");
  }
  {
    SkinnedDoc a;
    a.build();
    a.d.j["skins"][0]["inverseBindMatrices"] = a.matrices({dmat4(1.0)});
    expect_error(a.d, "has 1 matrices for 2 joints");
  }
  {
    SkinnedDoc a;
    a.build();
    a.d.j["nodes"][2]["skin"] = 5;
    expect_error(a.d, "refers to missing skin 5");
  }
  {
    SkinnedDoc a;
    a.build();
    a.d.j["skins"][0]["joints"] = {0, 9};
    expect_error(a.d, "joint 1 is missing node 9");
  }
}

}  // namespace
}  // namespace loader_test
