// glTF loader tests: KHR_lights_punctual lights in world space with the
// extension's defaults and checks, and the features vkrt does not apply
// (skins, animations, orthographic cameras), each listed once.
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "test_loader_doc.hpp"

namespace {

using namespace loader_test;
using Type = vkrt::Light::Type;

// A triangle, then one node per light (children of node 0 where `parented`).
Doc with_lights(const json& lights) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  d.j["extensionsUsed"] = {"KHR_lights_punctual"};
  d.j["extensions"] = {{"KHR_lights_punctual", {{"lights", lights}}}};
  return d;
}

int light_node(Doc& d, int light, const json& transform = json::object()) {
  json node = transform;
  node["extensions"] = {{"KHR_lights_punctual", {{"light", light}}}};
  const int n = d.push("nodes", node);
  d.j["scenes"][0]["nodes"].push_back(n);
  return n;
}

using LoaderLights = LoaderTest;

// Position from the node's world transform, direction its -Z (normalised,
// unaffected by scale, as are intensity and range); defaults: colour 1,
// intensity 1, infinite range (0), cones 0 and pi/4; in node order.
TEST_F(LoaderLights, InstancedInWorldSpaceWithTheExtensionsDefaults) {
  Doc d = with_lights({{{"type", "spot"}, {"name", "torch"}, {"spot", json::object()}},
                       {{"type", "directional"}, {"color", {1, 0.5, 0}}, {"intensity", 3}},
                       {{"type", "point"}, {"range", 4}, {"intensity", 20}}});
  const float h = std::sqrt(0.5f);  // 90 degrees about y: -z turns to -x
  const int parent = light_node(d, 0, {{"translation", {1, 2, 3}}, {"rotation", {0, h, 0, h}}, {"scale", {5, 5, 5}}});
  d.j["nodes"][parent]["children"] = {d.push("nodes", {{"translation", {0, 0, 1}},
                                                       {"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}})};
  light_node(d, 1);
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.lights.size(), 3u);
  const vkrt::Light& spot = s.lights[0];
  EXPECT_EQ(spot.type, Type::Spot);
  EXPECT_EQ(spot.name, "torch");
  EXPECT_EQ(spot.position, vec3(1, 2, 3));
  EXPECT_LT(glm::distance(spot.direction, vec3(-1, 0, 0)), 1e-6f);
  EXPECT_EQ(spot.colour, vec3(1));
  EXPECT_EQ(spot.intensity, 1.0f);
  EXPECT_EQ(spot.range, 0.0f);
  EXPECT_EQ(spot.inner_cone, 0.0f);
  EXPECT_FLOAT_EQ(spot.outer_cone, glm::quarter_pi<float>());
  const vkrt::Light& point = s.lights[1];  // the child, depth first before the next root
  EXPECT_EQ(point.type, Type::Point);
  EXPECT_LT(glm::distance(point.position, vec3(6, 2, 3)), 1e-5f);  // +z of the turned, scaled parent
  EXPECT_EQ(point.range, 4.0f);  // not scaled
  EXPECT_EQ(point.intensity, 20.0f);
  const vkrt::Light& sun = s.lights[2];
  EXPECT_EQ(sun.type, Type::Directional);
  EXPECT_EQ(sun.direction, vec3(0, 0, -1));
  EXPECT_EQ(sun.colour, vec3(1, 0.5f, 0));
  EXPECT_EQ(sun.intensity, 3.0f);
}

TEST_F(LoaderLights, SpotConesAreRead) {
  Doc d = with_lights(json::array({{{"type", "spot"}, {"spot", {{"innerConeAngle", 0.25}, {"outerConeAngle", 1.5}}}}}));
  light_node(d, 0);
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].inner_cone, 0.25f);
  EXPECT_EQ(s.lights[0].outer_cone, 1.5f);
}

TEST_F(LoaderLights, BadValuesAreErrorsNamingTheLight) {
  struct Case {
    json light;
    std::string message;
  } cases[] = {
      {{{"type", "area"}}, "light 0 'l' has type 'area', expected directional, point or spot"},
      {{{"type", "spot"}, {"spot", {{"innerConeAngle", 0.5}, {"outerConeAngle", 0.5}}}},
       "light 0 'l' has spot cone angles inner 0.5 and outer 0.5, expected 0 <= inner < outer <= pi/2"},
      {{{"type", "spot"}, {"spot", {{"outerConeAngle", 1.6}}}}, "inner 0 and outer 1.6, expected 0 <= inner"},
      {{{"type", "spot"}, {"spot", {{"innerConeAngle", -0.1}}}}, "inner -0.1 and outer 0.785398163"},
      {{{"type", "point"}, {"intensity", -1}}, "light 0 'l' has intensity -1, expected a finite number >= 0"},
      {{{"type", "point"}, {"range", 0}}, "light 0 'l' has range 0, expected a number > 0"},
      {{{"type", "directional"}, {"range", 2}}, "is directional but has a range (allowed only on point and spot lights)"},
      {{{"type", "point"}, {"color", {1, 2, 1}}}, "light 0 'l' has color[1] 2, outside [0, 1]"},
      {{{"type", "point"}, {"color", {1, 1}}}, "light 0 'l' color is not an array of 3 numbers"},
  };
  for (Case& c : cases) {
    c.light["name"] = "l";
    Doc d = with_lights(json::array({c.light}));
    light_node(d, 0);
    expect_error(d, c.message);
  }
}

TEST_F(LoaderLights, MissingLightIndexIsAnErrorNamingTheNode) {
  Doc d = with_lights(json::array({{{"type", "point"}}}));
  const int n = light_node(d, 3);
  d.j["nodes"][n]["name"] = "lamp";
  expect_error(d, "node 1 'lamp' refers to missing light 3: the file has 1 lights");
  d.j["nodes"][n]["extensions"]["KHR_lights_punctual"] = json::object();
  expect_error(d, "node 1 'lamp' has a KHR_lights_punctual extension without a light index");
  d.j.erase("extensions");
  d.j["nodes"][n]["extensions"]["KHR_lights_punctual"]["light"] = 0;
  expect_error(d, "node 1 'lamp' refers to missing light 0: the file has 0 lights");
}

TEST_F(LoaderLights, DegenerateTransformIsAnError) {
  Doc d = with_lights(json::array({{{"type", "spot"}, {"spot", json::object()}}}));
  light_node(d, 0, {{"scale", {1, 1, 0}}});
  expect_error(d, "node 1 (light 0) has a degenerate or non-finite transform");
  d.j["extensions"]["KHR_lights_punctual"]["lights"][0] = {{"type", "point"}};  // no direction to lose
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].direction, vec3(0, 0, -1));
}

// ---- what vkrt does not apply, each once ------------------------------------

using LoaderFeatures = LoaderTest;

TEST_F(LoaderFeatures, AnimationsAndOrthographicCamerasAreListed) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  const int times = d.accessor(d.view(std::vector<float>{0, 1}), kFloat, 2, "SCALAR");
  const int values = d.positions({{0, 0, 0}, {1, 0, 0}});
  const json animation = {{"samplers", {{{"input", times}, {"output", values}}}},
                          {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}};
  d.j["animations"] = {animation, animation};
  d.j["skins"] = {{{"joints", {0}}}};  // used by no node: nothing to say about it
  const json ortho = {{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}};
  d.j["cameras"] = {ortho, {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}}};
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.ignored_features,
            (std::vector<std::string>{"2 animations: not played; the scene is shown as its nodes are",
                                      "1 orthographic camera: not used (vkrt takes the first perspective camera)"}));
  EXPECT_EQ(s.positions, kTri);  // the rest pose, not the animation's first key
}

TEST_F(LoaderFeatures, APlainFileHasNothingToSay) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  const vkrt::Scene s = load(d);
  EXPECT_TRUE(s.ignored_features.empty());
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_TRUE(s.lights.empty());
}

}  // namespace
