// EXT_mesh_gpu_instancing (issue 23, item 3): each instance is the node's
// mesh at the node's world transform times the instance's T * R * S;
// attributes of different counts, missing accessors, zero rotations and
// counts beyond the scene limit are refused before anything is expanded; a
// file that requires the extension loads. And Scene::instances (two levels):
// kept as GltfLoadOptions::instances says, flattening to the scene's very
// triangles.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/instances.hpp"
#include "test_loader_doc.hpp"

namespace loader_test {
namespace {

class LoaderInstancing : public LoaderTest {};

// The triangle on node 0 (translated by (0, 5, 0), which the instances'
// rotations and scales do not commute with), with instances.
Doc instanced(const std::vector<vec3>& t, const std::vector<vec4>& r, const std::vector<vec3>& s) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  d.j["nodes"][0]["translation"] = {0.0, 5.0, 0.0};
  json attributes = json::object();
  if (!t.empty()) attributes["TRANSLATION"] = d.positions(t);
  if (!r.empty()) attributes["ROTATION"] = d.vec4s(r);
  if (!s.empty()) attributes["SCALE"] = d.positions(s);
  d.j["nodes"][0]["extensions"] = {{"EXT_mesh_gpu_instancing", {{"attributes", attributes}}}};
  d.j["extensionsUsed"] = json::array({"EXT_mesh_gpu_instancing"});
  d.j["extensionsRequired"] = json::array({"EXT_mesh_gpu_instancing"});
  return d;
}

TEST_F(LoaderInstancing, EachInstanceIsTheNodeTimesItsTrs) {
  const float h = std::sqrt(0.5f);
  const std::vector<vec3> t = {{0, 0, 0}, {10, 0, 0}, {0, 20, 0}};
  const std::vector<vec4> r = {{0, 0, 0, 1}, {0, 0, h, h}, {0, 0, 0, 1}};  // the second turned 90 degrees about z
  const std::vector<vec3> s = {{1, 1, 1}, {1, 1, 1}, {2, 3, 1}};
  const vkrt::Scene scene = load(instanced(t, r, s));
  ASSERT_EQ(scene.triangle_count(), 3u);
  EXPECT_EQ(scene.mesh_instances, 3u);
  for (size_t i = 0; i < 3; ++i) {
    const glm::dmat4 node = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 5, 0));
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(t[i]));
    m *= glm::mat4_cast(glm::dquat(r[i].w, r[i].x, r[i].y, r[i].z));
    m = glm::scale(m, glm::dvec3(s[i]));
    for (size_t k = 0; k < 3; ++k) {
      const glm::dvec3 want = glm::dvec3(node * m * glm::dvec4(glm::dvec3(kTri[k]), 1.0));
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(scene.positions[3 * i + k][c], want[c], 1e-5) << "instance " << i << " corner " << k;
    }
  }
  // Attributes may be absent: translations only.
  const vkrt::Scene moved = load(instanced({{1, 2, 3}, {4, 5, 6}}, {}, {}));
  ASSERT_EQ(moved.triangle_count(), 2u);
  EXPECT_EQ(moved.positions[3], vec3(4, 10, 6));
}

TEST_F(LoaderInstancing, MalformedInstancesAreRefused) {
  expect_error(instanced({{0, 0, 0}, {1, 0, 0}}, {}, {{1, 1, 1}}), "SCALE has 1 instances, another attribute 2");
  expect_error(instanced({{0, 0, 0}}, {{0, 0, 0, 0}}, {}), "ROTATION 0 is not a rotation");
  Doc none = instanced({{0, 0, 0}}, {}, {});
  none.j["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = json::object();
  expect_error(none, "has none of TRANSLATION, ROTATION and SCALE");
  Doc missing = instanced({{0, 0, 0}}, {}, {});
  missing.j["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["TRANSLATION"] = 99;
  expect_error(missing, "TRANSLATION refers to a missing accessor");
  // 2^29 instances claimed over 12 bytes: refused from the count, before any read.
  Doc huge = instanced({{0, 0, 0}}, {}, {});
  const int a = huge.j["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["TRANSLATION"];
  huge.j["accessors"][a]["count"] = 1 << 29;
  expect_error(huge, "draws 536870912 instances of 1 triangles, more than vkrt's limit");
}

vkrt::GltfLoadOptions with_instances(vkrt::InstancesMode mode) {
  vkrt::GltfLoadOptions o;
  o.instances = mode;
  return o;
}

// Auto keeps a scene whose mesh is drawn more than once: one distinct mesh
// in its own space, an instance per EXT_mesh_gpu_instancing entry, and its
// flattening is the flattened scene bit for bit (mirrored instances too).
TEST_F(LoaderInstancing, InstancesKeptFlattenToTheScenesTriangles) {
  const float h = std::sqrt(0.5f);
  const std::vector<vec3> t = {{0, 0, 0}, {10, 0, 0}, {0, 20, 0}};
  const std::vector<vec4> r = {{0, 0, 0, 1}, {0, 0, h, h}, {0.3f, 0.1f, 0, 0.9486833f}};
  const std::vector<vec3> s = {{1, 1, 1}, {-1, 1, 1}, {2, 3, 0.5f}};  // the second mirrored
  const Doc d = instanced(t, r, s);
  const vkrt::Scene flat = load(d);
  EXPECT_FALSE(flat.instances);  // the library's default: Flatten
  const vkrt::Scene scene = load(d, "scene.gltf", with_instances(vkrt::InstancesMode::Auto));
  ASSERT_TRUE(scene.instances);
  ASSERT_EQ(scene.instances->meshes.size(), 1u);
  ASSERT_EQ(scene.instances->instances.size(), 3u);
  EXPECT_EQ(scene.instances->meshes[0], std::vector<vec3>(kTri.begin(), kTri.end()));
  EXPECT_TRUE(vkrt::mirrors(scene.instances->instances[1].object_to_world));
  EXPECT_EQ(vkrt::flatten_instances(*scene.instances), flat.positions);
  EXPECT_EQ(scene.positions, flat.positions);
  for (uint32_t i = 0; i < 3; ++i) EXPECT_EQ(scene.instances->instances[i].first_prim, i);
}

// A mesh drawn once: Auto flattens, TwoLevel keeps it (one instance); a
// mesh on two nodes is one mesh, two instances.
TEST_F(LoaderInstancing, InstancesKeptByTheRule) {
  Doc once;
  once.triangle_mesh(once.positions(kTri));
  EXPECT_FALSE(load(once, "once.gltf", with_instances(vkrt::InstancesMode::Auto)).instances);
  const vkrt::Scene forced = load(once, "once.gltf", with_instances(vkrt::InstancesMode::TwoLevel));
  ASSERT_TRUE(forced.instances);
  EXPECT_EQ(forced.instances->instances.size(), 1u);

  Doc shared;
  shared.triangle_mesh(shared.positions(kTri));
  shared.j["nodes"][0]["translation"] = {1.0, 0.0, 0.0};
  shared.push("nodes", {{"mesh", 0}, {"translation", {0.0, 0.0, 3.0}}});
  shared.j["scenes"][0]["nodes"].push_back(1);
  const vkrt::Scene two = load(shared, "shared.gltf", with_instances(vkrt::InstancesMode::Auto));
  ASSERT_TRUE(two.instances);
  EXPECT_EQ(two.instances->meshes.size(), 1u);
  EXPECT_EQ(two.instances->instances.size(), 2u);
  EXPECT_EQ(vkrt::flatten_instances(*two.instances), two.positions);

  // An instance stretched 10^5 times more one way than another: the scene
  // is flattened (two levels would lose too much precision), and says so.
  const vkrt::Scene thin = load(instanced({{0, 0, 0}, {3, 0, 0}}, {}, {{1, 1, 1}, {1, 1, 1e-5f}}), "thin.gltf",
                                with_instances(vkrt::InstancesMode::Auto));
  EXPECT_FALSE(thin.instances);
  EXPECT_TRUE(has(thin.ignored_features, "condition number")) << ::testing::PrintToString(thin.ignored_features);
  EXPECT_EQ(thin.triangle_count(), 2u);
}

}  // namespace
}  // namespace loader_test
