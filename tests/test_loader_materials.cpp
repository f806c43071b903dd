// glTF loader tests: materials (glTF 2.0 §3.9, every Material field, the
// schema's ranges, KHR_materials_emissive_strength), texture references
// (texture coordinate sets, KHR_texture_transform), textures (samplers,
// names, failures as warnings or, strict, errors) and the material and
// texture extensions vkrt does not apply.
#include <cmath>

#include "test_loader_doc.hpp"

namespace {

using namespace loader_test;
using vkrt::AlphaMode;

// One triangle drawn with material 0 (the caller fills d.j["materials"]).
Doc one_material(const json& material) {
  Doc d;
  d.triangle_mesh(d.positions(kTri))["material"] = 0;
  d.j["materials"] = json::array({material});
  return d;
}

using LoaderMaterials = LoaderTest;

TEST_F(LoaderMaterials, EveryFactorIsRead) {
  Doc d = one_material({{"name", "gold"},
                        {"pbrMetallicRoughness",
                         {{"baseColorFactor", {1.0, 0.766, 0.336, 0.5}}, {"metallicFactor", 0.25}, {"roughnessFactor", 0.75}}},
                        {"normalTexture", {{"index", 0}, {"scale", 2.5}}},
                        {"occlusionTexture", {{"index", 0}, {"strength", 0.3}}},
                        {"emissiveFactor", {0.2, 0.1, 0.0}},
                        {"alphaMode", "MASK"},
                        {"alphaCutoff", 0.7},
                        {"doubleSided", true}});
  d.texture();
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.materials.size(), 1u);
  const vkrt::Material& m = s.materials[0];
  EXPECT_EQ(m.name, "gold");
  EXPECT_EQ(m.base_color, vec4(1.0f, 0.766f, 0.336f, 0.5f));
  EXPECT_EQ(m.metallic, 0.25f);
  EXPECT_EQ(m.roughness, 0.75f);
  EXPECT_EQ(m.normal_scale, 2.5f);
  EXPECT_EQ(m.occlusion_strength, 0.3f);
  EXPECT_EQ(m.emissive, vec3(0.2f, 0.1f, 0.0f));
  EXPECT_EQ(m.alpha_mode, AlphaMode::Mask);
  EXPECT_EQ(m.alpha_cutoff, 0.7f);
  EXPECT_TRUE(m.double_sided);
}

// §3.9 and material.schema.json defaults for a material with no properties.
TEST_F(LoaderMaterials, DefaultsAreTheSpecifications) {
  const vkrt::Scene s = load(one_material(json::object()));
  const vkrt::Material& m = s.materials[0];
  EXPECT_EQ(m.base_color, vec4(1.0f));
  EXPECT_EQ(m.metallic, 1.0f);
  EXPECT_EQ(m.roughness, 1.0f);
  EXPECT_EQ(m.emissive, vec3(0.0f));
  EXPECT_EQ(m.alpha_mode, AlphaMode::Opaque);
  EXPECT_EQ(m.alpha_cutoff, 0.5f);
  EXPECT_FALSE(m.double_sided);
  EXPECT_EQ(m.normal_scale, 1.0f);
  EXPECT_EQ(m.occlusion_strength, 1.0f);
  for (const vkrt::TextureRef* r : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                                    &m.occlusion_texture, &m.emissive_texture})
    EXPECT_FALSE(r->used());
}

TEST_F(LoaderMaterials, AlphaModes) {
  EXPECT_EQ(load(one_material({{"alphaMode", "OPAQUE"}}), "o.gltf").materials[0].alpha_mode, AlphaMode::Opaque);
  EXPECT_EQ(load(one_material({{"alphaMode", "BLEND"}}), "b.gltf").materials[0].alpha_mode, AlphaMode::Blend);
  EXPECT_EQ(load(one_material({{"alphaMode", "MASK"}}), "m.gltf").materials[0].alpha_mode, AlphaMode::Mask);
  expect_error(one_material({{"name", "glass"}, {"alphaMode", "TRANSLUCENT"}}),
               "material 0 'glass' has alphaMode 'TRANSLUCENT', expected OPAQUE, MASK or BLEND");
}

TEST_F(LoaderMaterials, OutOfRangeFactorsAreErrors) {
  struct Case {
    json material;
    std::string message;
  } cases[] = {
      {{{"pbrMetallicRoughness", {{"metallicFactor", 1.5}}}}, "material 0 'm' has metallicFactor 1.5, outside [0, 1]"},
      {{{"pbrMetallicRoughness", {{"roughnessFactor", -0.25}}}}, "has roughnessFactor -0.25, outside [0, 1]"},
      {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 2, 1}}}}}, "has baseColorFactor[2] 2, outside [0, 1]"},
      {{{"emissiveFactor", {0, 1.25, 0}}}, "has emissiveFactor[1] 1.25, outside [0, 1]"},
      {{{"occlusionTexture", {{"index", 0}, {"strength", 2}}}}, "has occlusionTexture.strength 2, outside [0, 1]"},
      {{{"alphaCutoff", -0.5}}, "has alphaCutoff -0.5, expected a finite number >= 0"},
      {{{"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", -1}}}}}},
       "KHR_materials_emissive_strength emissiveStrength -1, expected a finite number >= 0"},
  };
  for (Case& c : cases) {
    c.material["name"] = "m";
    Doc d = one_material(c.material);
    d.texture();
    expect_error(d, c.message);
  }
}

TEST_F(LoaderMaterials, EmissiveStrengthMultipliesTheFactor) {
  const vkrt::Scene s = load(one_material(
      {{"emissiveFactor", {1.0, 0.5, 0.0}}, {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}}}));
  EXPECT_EQ(s.materials[0].emissive, vec3(4.0f, 2.0f, 0.0f));
  EXPECT_TRUE(s.ignored_features.empty());  // it is applied, not ignored
}

// Every slot with its own texture and set; a texture two slots share is
// decoded once; the scene's textures are in first-use order.
TEST_F(LoaderMaterials, EveryTextureSlotIsRead) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["material"] = 0;
  prim["attributes"]["TEXCOORD_0"] = d.vec2s({{0, 0}, {1, 0}, {0, 1}});
  prim["attributes"]["TEXCOORD_1"] = d.vec2s({{0, 0}, {0.5f, 0}, {0, 0.5f}});
  const int a = d.texture(), b = d.texture(), c = d.texture();
  d.j["materials"] = {{{"pbrMetallicRoughness",
                        {{"baseColorTexture", {{"index", c}}}, {"metallicRoughnessTexture", {{"index", a}, {"texCoord", 1}}}}},
                       {"normalTexture", {{"index", b}}},
                       {"occlusionTexture", {{"index", a}, {"texCoord", 1}}},
                       {"emissiveTexture", {{"index", c}, {"texCoord", 1}}}}};
  const vkrt::Scene s = load(d);
  const vkrt::Material& m = s.materials[0];
  ASSERT_EQ(s.textures.size(), 3u);
  EXPECT_EQ(m.base_color_texture.texture, 0);  // glTF texture 2, first used
  EXPECT_EQ(m.metallic_roughness_texture.texture, 1);
  EXPECT_EQ(m.normal_texture.texture, 2);
  EXPECT_EQ(m.occlusion_texture.texture, 1);
  EXPECT_EQ(m.emissive_texture.texture, 0);
  EXPECT_EQ(m.base_color_texture.texcoord, 0u);
  EXPECT_EQ(m.metallic_roughness_texture.texcoord, 1u);
  EXPECT_EQ(m.normal_texture.texcoord, 0u);
  EXPECT_EQ(m.emissive_texture.texcoord, 1u);
  EXPECT_EQ(s.textures[0].name, "image 2 (texture 2)");
  EXPECT_EQ(s.texcoords.size(), 3u);
  EXPECT_EQ(s.texcoords1, (std::vector<vec2>{{0, 0}, {0.5f, 0}, {0, 0.5f}}));
}

TEST_F(LoaderMaterials, SetsBeyondOneWarnAndAreNotUsed) {
  Doc d = one_material({{"name", "decal"}, {"emissiveTexture", {{"index", 0}, {"texCoord", 2}}}});
  d.texture();
  const vkrt::Scene s = load(d);
  EXPECT_FALSE(s.materials[0].emissive_texture.used());
  EXPECT_TRUE(s.textures.empty());  // not decoded
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0],
            "material 0 'decal' emissive texture reads TEXCOORD_2, but vkrt reads sets 0 and 1 only: the texture "
            "is not used");
  Doc bad = one_material({{"emissiveTexture", {{"index", 0}, {"texCoord", -1}}}});
  bad.texture();
  expect_error(bad, "material 0 emissive texture has texCoord -1, below 0");
}

// uv' = T * R * S * uv with the rotation counter-clockwise in UV space:
// KHR_texture_transform's example (offset [0, 1], rotation pi/2, scale 0.5)
// maps the unit square onto the image's lower left quadrant, turned.
TEST_F(LoaderMaterials, TextureTransformIsTranslationRotationScale) {
  Doc d = one_material(
      {{"pbrMetallicRoughness",
        {{"baseColorTexture",
          {{"index", 0},
           {"extensions",
            {{"KHR_texture_transform", {{"offset", {0, 1}}, {"rotation", 1.57079632679}, {"scale", {0.5, 0.5}}}}}}}}}}});
  d.texture();
  const glm::mat3x2 t = load(d).materials[0].base_color_texture.transform;
  auto apply = [&](vec2 uv) { return t * vec3(uv, 1.0f); };
  const std::pair<vec2, vec2> cases[] = {
      {{0, 0}, {0, 1}}, {{1, 0}, {0, 0.5f}}, {{0, 1}, {0.5f, 1}}, {{1, 1}, {0.5f, 0.5f}}};
  for (const auto& [uv, want] : cases)
    EXPECT_NEAR(glm::distance(apply(uv), want), 0.0f, 1e-6f) << uv.x << "," << uv.y;
  // Offset and scale alone, and the identity without the extension.
  Doc os = one_material({{"pbrMetallicRoughness",
                          {{"baseColorTexture",
                            {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.25, 0.5}}, {"scale", {2, 3}}}}}}}}}}});
  os.texture();
  const glm::mat3x2 u = load(os, "os.gltf").materials[0].base_color_texture.transform;
  EXPECT_NEAR(glm::distance(u * vec3(1, 1, 1), vec2(2.25f, 3.5f)), 0.0f, 1e-6f);
  Doc plain = one_material({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  plain.texture();
  EXPECT_EQ(load(plain, "plain.gltf").materials[0].base_color_texture.transform, glm::mat3x2(1, 0, 0, 1, 0, 0));
}

TEST_F(LoaderMaterials, TextureTransformTexCoordOverrides) {
  Doc d = one_material({{"normalTexture",
                         {{"index", 0}, {"texCoord", 0}, {"extensions", {{"KHR_texture_transform", {{"texCoord", 1}}}}}}}});
  d.texture();
  EXPECT_EQ(load(d).materials[0].normal_texture.texcoord, 1u);
}

TEST_F(LoaderMaterials, TextureTransformBadValuesAreErrors) {
  Doc d = one_material({{"name", "m"},
                        {"occlusionTexture",
                         {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0, 1, 2}}}}}}}}});
  d.texture();
  expect_error(d, "material 0 'm' occlusion texture KHR_texture_transform offset is not an array of 2 numbers");
  d.j["materials"][0]["occlusionTexture"]["extensions"]["KHR_texture_transform"] = {{"rotation", "half"}};
  expect_error(d, "KHR_texture_transform rotation is not a number");
}

// A material no drawn primitive uses keeps its factors; its textures stay
// undecoded (so an undecodable one says nothing).
TEST_F(LoaderMaterials, UnusedMaterialsDecodeNothing) {
  Doc d = one_material({{"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}}}});
  d.j["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorFactor", {0, 1, 0, 1}}, {"baseColorTexture", {{"index", 0}}}}}});
  d.texture(kNotAnImage);
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[1].base_color, vec4(0, 1, 0, 1));
  EXPECT_FALSE(s.materials[1].base_color_texture.used());
  EXPECT_TRUE(s.textures.empty());
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_TRUE(s.texcoords.empty());
}

TEST_F(LoaderMaterials, UnappliedMaterialExtensionsAreListedOnceWithCounts) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  const json sheen = {{"KHR_materials_sheen", json::object()}};
  const json clearcoat = {{"KHR_materials_clearcoat", {{"clearcoatFactor", 1}}}};
  const json both = {{"KHR_materials_clearcoat", json::object()}, {"KHR_materials_transmission", json::object()}};
  d.j["materials"] = {{{"extensions", clearcoat}}, {{"extensions", both}}, {{"extensions", sheen}},
                      {{"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 2}}}}}}};
  json p0 = prim;
  d.j["meshes"][0]["primitives"] = json::array();
  for (int m : {0, 1, 3}) {  // material 2 (sheen) is not drawn
    p0["material"] = m;
    d.j["meshes"][0]["primitives"].push_back(p0);
  }
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.ignored_features,
            (std::vector<std::string>{
                "KHR_materials_clearcoat on 2 materials: not applied (drawn with the metallic-roughness parameters)",
                "KHR_materials_transmission on 1 material: not applied (drawn with the metallic-roughness parameters)"}));
}

// ---- textures: samplers, names, failures ------------------------------------

using LoaderTextures = LoaderTest;

TEST_F(LoaderTextures, SamplerFiltersAndWrapsAreRead) {
  Doc d = one_material({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  d.j["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9987}, {"wrapS", 33648}, {"wrapT", 33071}}};
  d.j["images"] = {{{"uri", kPng2x1}, {"name", "bricks"}}};
  d.j["textures"] = {{{"source", 0}, {"sampler", 0}, {"name", "wall"}}};
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.textures.size(), 1u);
  const vkrt::Texture& t = s.textures[0];
  EXPECT_EQ(t.mag_filter, 9728);
  EXPECT_EQ(t.min_filter, 9987);
  EXPECT_EQ(t.wrap_s, 33648);
  EXPECT_EQ(t.wrap_t, 33071);
  EXPECT_EQ(t.name, "image 0 'bricks' (texture 0 'wall')");
}

TEST_F(LoaderTextures, BadSamplerValuesAreErrors) {
  Doc d = one_material({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  d.texture(kPng2x1, 0);
  d.j["samplers"] = {{{"magFilter", 9987}, {"name", "s"}}};
  expect_error(d, "sampler 0 's' has magFilter 9987, expected 9728 (NEAREST) or 9729 (LINEAR)");
  d.j["samplers"] = {{{"wrapS", 1}}};
  expect_error(d, "sampler 0 has wrapS 1, expected 33071");
  d.j["textures"][0]["sampler"] = 4;
  expect_error(d, "texture 0 refers to missing sampler 4: the file has 1 samplers");
}

// An image that cannot be decoded: one warning naming it and every material
// that uses it; they keep their factors.
TEST_F(LoaderTextures, UndecodableImageWarnsOnceAndMaterialsKeepTheirFactors) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["material"] = 0;
  json second = prim;
  second["material"] = 1;
  d.j["meshes"][0]["primitives"].push_back(second);
  d.j["images"] = {{{"uri", kNotAnImage}, {"name", "rust"}}};
  d.j["textures"] = {{{"source", 0}}};
  d.j["materials"] = {{{"name", "hull"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1}}, {"baseColorTexture", {{"index", 0}}}}}},
                      {{"name", "deck"}, {"emissiveFactor", {1, 1, 1}}, {"emissiveTexture", {{"index", 0}}}}};
  const vkrt::Scene s = load(d);
  EXPECT_FALSE(s.materials[0].base_color_texture.used());
  EXPECT_FALSE(s.materials[1].emissive_texture.used());
  EXPECT_EQ(s.materials[0].base_color, vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(s.materials[1].emissive, vec3(1.0f));
  EXPECT_TRUE(s.textures.empty());
  EXPECT_TRUE(s.texcoords.empty());  // no texture is used after all
  ASSERT_EQ(s.warnings.size(), 1u) << s.warnings[1];
  const std::string& w = s.warnings[0];
  EXPECT_EQ(w.rfind("image 0 'rust' (texture 0) cannot be decoded (PNG and JPEG are supported): ", 0), 0u) << w;
  EXPECT_NE(w.find(": material 0 'hull' base colour texture, material 1 'deck' emissive texture go without it and "
                   "keep their factors"),
            std::string::npos)
      << w;
}

TEST_F(LoaderTextures, MissingImageFileWarns) {
  Doc d = one_material({{"name", "m"}, {"normalTexture", {{"index", 0}}}});
  d.texture("missing.png");
  const vkrt::Scene s = load(d);
  EXPECT_FALSE(s.materials[0].normal_texture.used());
  EXPECT_TRUE(s.tangents.empty());  // no normal map is used after all
  ASSERT_EQ(s.warnings.size(), 1u);
  // The reason names the file it looked for.
  EXPECT_EQ(s.warnings[0].rfind("image 0 (texture 0) could not be read from 'missing.png' (no such file: ", 0), 0u)
      << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("missing.png): material 0 'm' normal texture goes without it and keeps its factor"),
            std::string::npos)
      << s.warnings[0];
}

TEST_F(LoaderTextures, StrictMakesTextureProblemsErrors) {
  vkrt::GltfLoadOptions strict;
  strict.strict = true;
  Doc d = one_material({{"name", "m"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  d.texture(kNotAnImage);
  expect_error(d, "image 0 (texture 0) cannot be decoded (PNG and JPEG are supported): ", strict);
  expect_error(d, "(used by material 0 'm' base colour texture)", strict);
  Doc missing = one_material({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  missing.texture("missing.png");
  expect_error(missing, "image 0 (texture 0) could not be read from 'missing.png'", strict);
  EXPECT_EQ(load(missing, "lenient.gltf").warnings.size(), 1u);  // not strict: a warning
}

// KHR_texture_basisu / EXT_texture_webp: without a fallback `source` the
// texture is not used, said once per extension; with one, the fallback is.
TEST_F(LoaderTextures, ExtensionOnlyImagesAreIgnoredFeatures) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["material"] = 0;
  prim["attributes"]["TEXCOORD_0"] = d.vec2s({{0, 0}, {1, 0}, {0, 1}});
  d.j["images"] = {{{"uri", kPng2x1}}, {{"uri", "data:image/ktx2;base64,AAAA"}}};
  d.j["textures"] = {{{"extensions", {{"KHR_texture_basisu", {{"source", 1}}}}}},
                     {{"extensions", {{"KHR_texture_basisu", {{"source", 1}}}}}},
                     {{"source", 0}, {"extensions", {{"EXT_texture_webp", {{"source", 1}}}}}}};
  d.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"metallicRoughnessTexture", {{"index", 1}}}}},
                       {"emissiveTexture", {{"index", 2}}}}};
  const vkrt::Scene s = load(d);
  const vkrt::Material& m = s.materials[0];
  EXPECT_FALSE(m.base_color_texture.used());
  EXPECT_FALSE(m.metallic_roughness_texture.used());
  EXPECT_TRUE(m.emissive_texture.used());  // the PNG fallback
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(s.ignored_features,
            (std::vector<std::string>{"2 textures have their image only in KHR_texture_basisu, which vkrt does not "
                                      "decode (no fallback source): not used"}));
}

}  // namespace
