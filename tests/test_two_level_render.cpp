// The renderer through two levels (issue 23, items 1 and 3): a hit names an
// instance and its mesh's triangle, and shading reads the mesh's attributes
// in its own space moved by the instance's transform (wf_shade.comp,
// RENDER_FEATURE_INSTANCES). Every pixel of the two-level render equals the
// CPU mirror's render of the flattened scene (the glTF loader's own
// flattening) within the tolerance the one-level renders meet, pixels with
// a ray near an edge aside, and the pixel-centre hits name the flattened
// primitives ray by ray against the double-precision reference: on a file
// whose meshes are drawn several times, mirrored, stretched and rotated,
// with texture coordinates, a base colour texture, a normal map with the
// file's tangents and one with generated ones, vertex colours, emissive
// instances sampled as lights and a stochastically transparent one.
#include <cmath>
#include <fstream>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "gltf_doc.hpp"
#include "render_helpers.hpp"
#include "render/camera_setup.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/instances.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using loader_test::Doc;
using loader_test::json;
using loader_test::kFloat;
using glm::vec2;
using glm::vec3;
using glm::vec4;

// A UV sphere of `stacks` x `slices` quads: positions, unit normals,
// texture coordinates and tangents along +u (w = 1), indexed.
int sphere_mesh(Doc& d, int material, bool tangents, bool colours) {
  const int stacks = 10, slices = 14;
  std::vector<vec3> p, n;
  std::vector<vec2> uv;
  std::vector<vec4> t, c;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j <= slices; ++j) {
      const float theta = std::numbers::pi_v<float> * float(i) / stacks;
      const float phi = 2.0f * std::numbers::pi_v<float> * float(j) / slices;
      const vec3 q(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      p.push_back(0.5f * q);
      n.push_back(q);
      uv.push_back({2.0f * float(j) / slices, float(i) / stacks});
      t.push_back({-std::sin(phi), 0.0f, std::cos(phi), 1.0f});
      c.push_back({0.5f + 0.5f * q.x, 0.6f, 0.5f + 0.5f * q.z, 1.0f});
    }
  std::vector<uint16_t> idx;
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const uint16_t a = uint16_t(i * (slices + 1) + j), b = uint16_t(a + slices + 1);
      for (uint16_t k : {a, b, uint16_t(a + 1), uint16_t(a + 1), b, uint16_t(b + 1)}) idx.push_back(k);
    }
  json attributes = {{"POSITION", d.positions(p)}, {"NORMAL", d.positions(n)}, {"TEXCOORD_0", d.vec2s(uv)}};
  if (tangents) attributes["TANGENT"] = d.vec4s(t);
  if (colours) attributes["COLOR_0"] = d.vec4s(c);
  return d.push("meshes", {{"primitives", {{{"attributes", attributes}, {"indices", d.indices(idx)}, {"material", material}}}}});
}

// A unit quad in the x-y plane facing +z (no normals: the geometric one).
int quad_mesh(Doc& d, int material) {
  const std::vector<vec3> p = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
  const std::vector<vec2> uv = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  const std::vector<uint16_t> idx = {0, 1, 2, 0, 2, 3};
  return d.push("meshes", {{"primitives",
                            {{{"attributes", {{"POSITION", d.positions(p)}, {"TEXCOORD_0", d.vec2s(uv)}}},
                              {"indices", d.indices(idx)},
                              {"material", material}}}}});
}

json node(int mesh, vec3 t, vec4 rotation = {0, 0, 0, 1}, vec3 scale = {1, 1, 1}) {
  return {{"mesh", mesh},
          {"translation", {t.x, t.y, t.z}},
          {"rotation", {rotation.x, rotation.y, rotation.z, rotation.w}},
          {"scale", {scale.x, scale.y, scale.z}}};
}

vec4 axis_angle(vec3 axis, float degrees) {
  const glm::quat q = glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
  return {q.x, q.y, q.z, q.w};
}

// The file: a textured ball with the file's tangents (a normal map) drawn
// four times (plain, mirrored, stretched and turned, mirrored in two axes
// and tilted); a vertex-coloured ball whose normal map's tangents the
// loader generates, twice (once mirrored; both scaled uniformly, as
// generated tangents differ under a non-uniform one: wf_shade.comp); an emissive textured panel
// twice (once mirrored); a blended (alpha 0.5) quad twice (once mirrored);
// a floor once; a camera. `emitters_only`: no punctual light, so that the
// panels (with the default light) light it, else a point light too.
std::string instanced_file(bool emitters_only) {
  Doc d;
  const int tex = d.texture();
  const int normal_tex = d.texture();
  d.push("materials", {{"pbrMetallicRoughness",
                        {{"baseColorTexture", {{"index", tex}}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.6}}},
                       {"normalTexture", {{"index", normal_tex}, {"scale", 0.8}}}});
  d.push("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.9, 0.9, 1.0}}, {"metallicFactor", 0.3},
                                                  {"roughnessFactor", 0.4}}},
                       {"normalTexture", {{"index", normal_tex}}}});
  d.push("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.2, 0.2, 1.0}}}},
                       {"emissiveFactor", {1.0, 0.75, 0.5}},
                       {"emissiveTexture", {{"index", tex}}},
                       {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}}});
  d.push("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {0.3, 0.8, 0.4, 0.5}}, {"metallicFactor", 0.0}}},
                       {"alphaMode", "BLEND"},
                       {"doubleSided", true}});
  d.push("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {0.7, 0.7, 0.7, 1.0}}, {"metallicFactor", 0.0}}}});
  const int ball = sphere_mesh(d, 0, true, false);
  const int coloured = sphere_mesh(d, 1, false, true);
  const int panel = quad_mesh(d, 2);
  const int leaf = quad_mesh(d, 3);
  const int floor = quad_mesh(d, 4);
  std::vector<json> nodes = {
      node(ball, {-1.2f, 0.5f, 0.0f}),
      node(ball, {0.0f, 0.5f, 0.0f}, axis_angle({0, 1, 0}, 30), {-1, 1, 1}),
      node(ball, {1.2f, 0.4f, 0.1f}, axis_angle({1, 1, 0}, 40), {1.4f, 0.7f, 1.0f}),
      node(ball, {0.6f, 1.3f, -0.8f}, axis_angle({0, 0, 1}, 25), {-0.8f, -0.8f, 0.8f}),
      node(coloured, {-0.6f, 1.3f, -0.6f}, axis_angle({0, 1, 1}, 60), {0.9f, 0.9f, 0.9f}),
      node(coloured, {-1.6f, 1.2f, -1.2f}, axis_angle({1, 0, 0}, 70), {-0.8f, 0.8f, 0.8f}),
      node(panel, {0.0f, 2.4f, 0.2f}, axis_angle({1, 0, 0}, 90), {2.0f, 1.0f, 1.0f}),
      node(panel, {1.9f, 1.0f, -0.8f}, axis_angle({0, 1, 0}, -60), {-1.0f, 1.0f, 1.0f}),
      node(leaf, {0.5f, 0.6f, 0.9f}, axis_angle({0, 1, 0}, 20), {0.8f, 0.8f, 0.8f}),
      node(leaf, {-0.5f, 0.7f, 0.8f}, axis_angle({0, 1, 0}, -20), {-0.8f, 0.8f, 0.8f}),
      node(floor, {0.0f, 0.0f, 0.0f}, axis_angle({1, 0, 0}, -90), {6.0f, 6.0f, 1.0f}),
  };
  std::vector<int> roots;
  for (const json& n : nodes) roots.push_back(d.push("nodes", n));
  const int camera = d.push("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.01}}}});
  // From (0.3, 1.6, 4.2) towards the balls (a -z camera turned down by 15 degrees).
  const vec4 down = axis_angle({1, 0, 0}, -15);
  roots.push_back(d.push("nodes", {{"camera", camera},
                                   {"translation", {0.3, 1.6, 4.2}},
                                   {"rotation", {down.x, down.y, down.z, down.w}}}));
  d.j["extensionsUsed"] = json::array({"KHR_materials_emissive_strength"});
  if (!emitters_only) {
    d.j["extensionsUsed"].push_back("KHR_lights_punctual");
    d.j["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}, {"intensity", 6.0}}}}}}};
    roots.push_back(d.push("nodes", {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}},
                                     {"translation", {1.5, 2.5, 2.0}}}));
  }
  d.j["scenes"] = {{{"nodes", roots}}};
  const std::string path = test::temp_path(emitters_only ? "instanced-lit.gltf" : "instanced.gltf");
  std::ofstream(path, std::ios::binary) << d.text();
  return path;
}

Scene load_instanced(bool emitters_only) {
  GltfLoadOptions o;
  o.instances = InstancesMode::Auto;  // meshes drawn more than once: two levels kept
  Scene scene = load_gltf(instanced_file(emitters_only), o);
  EXPECT_TRUE(scene.instances) << "the file's instances were not kept";
  return scene;
}

TEST(TwoLevelRender, TheFilesInstancesAreKeptWithTheirMeshesAttributes) {
  const Scene scene = load_instanced(false);
  ASSERT_TRUE(scene.instances);
  const InstancedGeometry& g = *scene.instances;
  EXPECT_EQ(g.meshes.size(), 5u);
  EXPECT_EQ(g.instances.size(), 11u);
  // Each mesh once, in its own space: per triangle a material, 3 per triangle of the rest.
  size_t triangles = 0;
  for (const auto& m : g.meshes) triangles += m.size() / 3;
  EXPECT_EQ(g.attributes.material_ids.size(), triangles);
  EXPECT_EQ(g.attributes.normals.size(), 3 * triangles);
  EXPECT_EQ(g.attributes.tangents.size(), 3 * triangles);
  EXPECT_EQ(g.attributes.texcoords.size(), 3 * triangles);
  EXPECT_EQ(g.attributes.colors.size(), 3 * triangles);
  EXPECT_EQ(g.mesh_first_prims()[1], uint32_t(g.meshes[0].size() / 3));
  // The first ball's first normal is the file's (its mesh space: unit, +y at the pole).
  EXPECT_NEAR(g.attributes.normals[0].y, 1.0f, 1e-6f);
}

RenderSettings settings_for(uint32_t integrator) {
  RenderSettings s = test::small_settings(64, 48, 4, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
  s.integrator = integrator;
  s.max_bounces = 3;
  return s;
}

TEST(TwoLevelRender, DirectLightingMatchesTheFlattenedSceneOnTheCpuPerPixel) {
  const Scene scene = load_instanced(false);
  ASSERT_TRUE(scene.instances);
  test::expect_matches_cpu(scene, settings_for(gpu::INTEGRATOR_DIRECT), 1e-4f, true);
}

TEST(TwoLevelRender, PathTracingWithInstancedEmittersMatchesTheFlattenedSceneOnTheCpuPerPixel) {
  const Scene scene = load_instanced(true);
  ASSERT_TRUE(scene.instances);
  test::GpuRender r = test::expect_matches_cpu(scene, settings_for(gpu::INTEGRATOR_PATH), 1e-4f, true);
  EXPECT_GT(r.out.shadow_rays(), 0u);
}

TEST(TwoLevelRender, WideBottomLevelsRenderTheSameImage) {
  const Scene scene = load_instanced(false);
  ASSERT_TRUE(scene.instances);
  test::expect_matches_cpu(scene, settings_for(gpu::INTEGRATOR_DIRECT), 1e-4f, true, Accel::Bvh8);
}

// The inspection views through two levels: the normals and base colour of
// the instances' surfaces and the flattened primitive ids, as flattened.
TEST(TwoLevelRender, InspectionViewsEqualTheFlattenedRender) {
  const Scene scene = load_instanced(false);
  ASSERT_TRUE(scene.instances);
  for (uint32_t mode : {gpu::VIEW_NORMALS, gpu::VIEW_BASE_COLOUR, gpu::VIEW_PRIMITIVE}) {
    RenderSettings s = settings_for(gpu::INTEGRATOR_DIRECT);
    s.view_mode = mode;
    s.spp = 1;
    const test::GpuRender one = test::render_gpu(scene, s);
    const test::GpuRender two =
        test::render_gpu(scene, s, DEFAULT_BUILDER, gpu::WAVEFRONT_DEFAULT_PATHS, DEFAULT_ACCEL, true);
    size_t differ = 0;
    for (size_t i = 0; i < one.out.image.pixels.size(); ++i)
      differ += test::max_abs_diff(one.out.image.pixels[i], two.out.image.pixels[i]) > 1e-4f;
    // Rays within rounding of an edge may hit the neighbour: a few pixels.
    EXPECT_LE(differ, one.out.image.pixels.size() / 100) << "view mode " << mode;
  }
}

}  // namespace
}  // namespace vkrt
