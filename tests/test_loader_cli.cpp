// The load line of the vkrt commands (host/cli/common.cpp): the summary
// line with the lights, then each warning and each feature vkrt does not
// apply on its own line, once; --strict turns texture problems into errors.
#include "test_loader_doc.hpp"
#include "test_support.hpp"

namespace {

using namespace loader_test;

size_t occurrences(const std::string& text, const std::string& word) {
  size_t n = 0;
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

// Two materials sharing an undecodable texture, an orthographic camera and a point light.
Doc noisy_scene() {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["material"] = 0;
  json second = prim;
  second["material"] = 1;
  d.j["meshes"][0]["primitives"].push_back(second);
  d.j["images"] = {{{"uri", kNotAnImage}}};
  d.j["textures"] = {{{"source", 0}}};
  d.j["materials"] = {{{"name", "a"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}},
                      {{"name", "b"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  d.j["cameras"] = {{{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}}};
  d.j["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}}}}}}};
  d.j["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
  return d;
}

using LoaderCli = LoaderTest;

TEST_F(LoaderCli, LoadLineThenWarningsAndNotesOnce) {
  const std::string scene = write("noisy.gltf", noisy_scene().text());
  const auto r = vkrt::test::run_vkrt("export-triangles " + scene + " " + (dir_ / "t.bin").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string first = "vkrt: loaded " + scene + ": 2 triangles, 1 mesh instances, 2 materials in ";
  ASSERT_NE(r.output.find(first), std::string::npos) << r.output;
  const std::string line = r.output.substr(r.output.find(first), r.output.find('\n', r.output.find(first)) - r.output.find(first));
  EXPECT_NE(line.find(" ms; 1 punctual light"), std::string::npos) << line;
  EXPECT_EQ(occurrences(r.output, "vkrt: warning: "), 1u) << r.output;
  EXPECT_NE(r.output.find("\nvkrt: warning: image 0 (texture 0) cannot be decoded"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("material 0 'a' base colour texture, material 1 'b' base colour texture"), std::string::npos);
  EXPECT_EQ(occurrences(r.output, "vkrt: note: "), 1u) << r.output;
  EXPECT_NE(r.output.find("\nvkrt: note: 1 orthographic camera: not used"), std::string::npos) << r.output;
}

TEST_F(LoaderCli, StrictMakesTheTextureAnError) {
  const std::string scene = write("noisy.gltf", noisy_scene().text());
  const auto r = vkrt::test::run_vkrt("export-triangles " + scene + " " + (dir_ / "t.bin").string() + " --strict");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(scene + ": image 0 (texture 0) cannot be decoded"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(used by material 0 'a' base colour texture)"), std::string::npos) << r.output;
}

TEST_F(LoaderCli, NoLightsSaysSo) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  const auto r = vkrt::test::run_vkrt("export-triangles " + write("plain.gltf", d.text()) + " " +
                                      (dir_ / "t.bin").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(" ms; no punctual lights\n"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("vkrt: warning"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("vkrt: note"), std::string::npos) << r.output;
}

// vkrt render of a file without lights: the default light, said so, with
// the AO rays asked for.
TEST_F(LoaderCli, RenderWithoutLightsUsesTheDefaultLight) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  const std::string json_path = (dir_ / "r.json").string();
  const auto r = vkrt::test::run_vkrt("render " + write("plain.gltf", d.text()) + " -o " + (dir_ / "r.exr").string() +
                                      " --width 16 --height 16 --spp 2 --integrator direct --ao 3 --json " + json_path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\nvkrt: no light in the file: lit by the default light (a directional light and a constant "
                          "sky), 3 AO rays per sample\n"),
            std::string::npos)
      << r.output;
  std::ifstream in(json_path);
  const json j = json::parse(in);
  EXPECT_GT(j["ao_rays"].get<uint64_t>(), 0u);
  EXPECT_EQ(j["bounce_rays"].get<uint64_t>(), 0u) << "direct light from a directional light needs no BSDF ray";
}

}  // namespace
