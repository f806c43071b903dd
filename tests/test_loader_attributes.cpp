// glTF loader tests: vertex data. Sparse accessors (glTF 2.0 §3.6.2.3) for
// every kind of read, KHR_mesh_quantization's component types and the
// normalized-integer table, COLOR_0, TEXCOORD_0/1 (present only when a used
// texture reads them), tangents (the file's, to world space, or per
// triangle) and morph targets at their default weights.
#include <cmath>

#include "test_loader_doc.hpp"

namespace {

using namespace loader_test;

// Adds a sparse substitution to accessor `a`: `indices` (of `index_type`)
// and the tightly packed `values`.
template <class I, class V>
void make_sparse(Doc& d, int a, const std::vector<I>& indices, int index_type, const std::vector<V>& values) {
  const int iv = d.view(indices), vv = d.view(values);
  d.j["accessors"][a]["sparse"] = {{"count", indices.size()},
                                   {"indices", {{"bufferView", iv}, {"componentType", index_type}}},
                                   {"values", {{"bufferView", vv}}}};
}

// A textured material 0 (base colour, set `set`) for the first primitive.
void textured(Doc& d, int set = 0) {
  d.j["meshes"][0]["primitives"][0]["material"] = 0;
  d.j["materials"] = {{{"name", "paint"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", d.texture()}, {"texCoord", set}}}}}}};
}

// ---- sparse accessors --------------------------------------------------------

using LoaderSparse = LoaderTest;

TEST_F(LoaderSparse, SubstitutesOverTheBufferView) {
  Doc d;
  const int pos = d.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {9, 9, 9}, {0, 0, 1}, {1, 0, 1}});
  make_sparse(d, pos, std::vector<uint16_t>{3, 5}, kUShort, std::vector<vec3>{{0, 1, 1}, {7, 0, 1}});
  d.triangle_mesh(pos);
  EXPECT_EQ(load(d).positions, (std::vector<vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, {7, 0, 1}}));
}

// Without a buffer view the base is zeros (SimpleSparseAccessor's layout).
TEST_F(LoaderSparse, SubstitutesOverZeros) {
  Doc d;
  const int pos = d.push("accessors", {{"componentType", kFloat}, {"count", 3}, {"type", "VEC3"}});
  make_sparse(d, pos, std::vector<uint8_t>{1, 2}, kUByte, std::vector<vec3>{{1, 0, 0}, {0, 1, 0}});
  d.triangle_mesh(pos);
  EXPECT_EQ(load(d).positions, kTri);
}

// Zeros no byte of the file bounds are capped (2^26 elements).
TEST_F(LoaderSparse, ZerosAreBounded) {
  Doc d;
  const int pos = d.push("accessors", {{"componentType", kFloat}, {"count", 1u << 30}, {"type", "VEC3"}});
  d.triangle_mesh(pos);
  expect_error(d, "accessor 0 (POSITION of mesh 0 primitive 0) has no buffer view and 1073741824 elements; vkrt "
                  "reads at most 1048576 elements without a buffer view");
}

TEST_F(LoaderSparse, IndicesTexcoordsNormalsAndColorsToo) {
  Doc d;
  const int pos = d.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
  const int idx = d.indices(std::vector<uint32_t>{0, 1, 2});
  make_sparse(d, idx, std::vector<uint32_t>{0}, kUInt, std::vector<uint32_t>{3});  // 3, 1, 2
  json& prim = d.triangle_mesh(pos, idx);
  const int uv = d.ints(std::vector<uint16_t>(8, 0), kUShort, "VEC2", 2, true);
  make_sparse(d, uv, std::vector<uint8_t>{3}, kUByte, std::vector<uint16_t>{65535, 0});
  const int n = d.positions(std::vector<vec3>(4, vec3(0, 0, 1)));
  make_sparse(d, n, std::vector<uint8_t>{1}, kUByte, std::vector<vec3>{{0, 1, 0}});
  const int c = d.vec4s(std::vector<vec4>(4, vec4(1)));
  make_sparse(d, c, std::vector<uint8_t>{2}, kUByte, std::vector<vec4>{{0, 0, 1, 0.5f}});
  prim["attributes"].update({{"TEXCOORD_0", uv}, {"NORMAL", n}, {"COLOR_0", c}});
  textured(d);
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.positions, (std::vector<vec3>{{1, 1, 0}, {1, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(s.texcoords, (std::vector<vec2>{{1, 0}, {0, 0}, {0, 0}}));
  EXPECT_EQ(s.normals, (std::vector<vec3>{{0, 0, 1}, {0, 1, 0}, {0, 0, 1}}));
  EXPECT_EQ(s.colors, (std::vector<vec4>{{1, 1, 1, 1}, {1, 1, 1, 1}, {0, 0, 1, 0.5f}}));
}

TEST_F(LoaderSparse, BadSparseDataIsAnErrorNamingTheAccessor) {
  struct Case {
    std::vector<uint16_t> indices;
    int index_type;
    std::string message;
  } cases[] = {
      {{1, 1}, kUShort, "accessor 0 (POSITION of mesh 0 primitive 0) sparse index 1 is 1, not above the one before it: sparse indices must strictly increase"},
      {{2, 1}, kUShort, "sparse index 1 is 1, not above the one before it"},
      {{0, 3}, kUShort, "sparse index 1 is 3, beyond its 3 elements"},
      {{0, 1}, kFloat, "has sparse indices of FLOAT, expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"},
  };
  for (const Case& c : cases) {
    Doc d;
    const int pos = d.positions(kTri);
    make_sparse(d, pos, c.indices, c.index_type, std::vector<vec3>{{1, 1, 1}, {2, 2, 2}});
    d.triangle_mesh(pos);
    expect_error(d, c.message);
  }
  Doc d;
  const int pos = d.positions(kTri);
  make_sparse(d, pos, std::vector<uint16_t>{0, 1}, kUShort, std::vector<vec3>{{1, 1, 1}, {2, 2, 2}});
  d.triangle_mesh(pos);
  d.j["accessors"][pos]["sparse"]["count"] = 4;
  expect_error(d, "has a sparse count of 4, expected 1 to its 3 elements");
  d.j["accessors"][pos]["sparse"]["count"] = 2;
  d.j["accessors"][pos]["sparse"]["values"]["byteOffset"] = 4;
  expect_error(d, "sparse values reads bytes [4, 28) beyond its buffer view of 24 bytes");
  d.j["accessors"][pos]["sparse"]["values"]["byteOffset"] = 0;
  d.j["bufferViews"][1]["byteStride"] = 4;
  expect_error(d, "sparse indices: its buffer view 1 has byteStride 4, but sparse data must be tightly packed");
  d.j["bufferViews"][1].erase("byteStride");
  d.j["accessors"][pos]["sparse"]["values"]["bufferView"] = 7;
  expect_error(d, "sparse values refers to missing buffer view 7");
}

// ---- KHR_mesh_quantization -------------------------------------------------

using LoaderQuantization = LoaderTest;

// §3.11's table: BYTE max(c / 127, -1), UNSIGNED_BYTE c / 255, SHORT
// max(c / 32767, -1), UNSIGNED_SHORT c / 65535; unnormalized: the value.
TEST_F(LoaderQuantization, ComponentTypesDecodeAsTheTableSays) {
  Doc d;
  d.j["extensionsUsed"] = {"KHR_mesh_quantization"};
  d.j["extensionsRequired"] = {"KHR_mesh_quantization"};
  // POSITION as unnormalized SHORT, 4-byte aligned elements (VEC3 + 2 padding bytes).
  const int pos = d.accessor(d.view(std::vector<int16_t>{0, 0, 0, 0, 2, 0, 0, 0, -3, 5, 7, 0}, 8), kShort, 3, "VEC3");
  json& prim = d.triangle_mesh(pos);
  // NORMAL as normalized BYTE: 127 -> 1, -127 -> -1, -128 -> -1 (clamped).
  const int n = d.accessor(d.view(std::vector<int8_t>{0, 0, 127, 0, 0, 0, -127, 0, 0, 0, -128, 0}, 4), kByte, 3, "VEC3");
  d.j["accessors"][n]["normalized"] = true;
  // TEXCOORD_0 as unnormalized UNSIGNED_BYTE (dequantized by a KHR_texture_transform scale).
  const int uv = d.ints(std::vector<uint8_t>{0, 0, 255, 0, 0, 128}, kUByte, "VEC2", 2, false);
  // TEXCOORD_1 as normalized SHORT and UNSIGNED_SHORT values.
  const int uv1 = d.ints(std::vector<int16_t>{32767, -32768, 16384, 0, 0, 0}, kShort, "VEC2", 2, true);
  prim["attributes"].update({{"NORMAL", n}, {"TEXCOORD_0", uv}, {"TEXCOORD_1", uv1}});
  prim["material"] = 0;
  d.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", d.texture()}}}}},
                       {"emissiveTexture", {{"index", 0}, {"texCoord", 1}}}}};
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.positions, (std::vector<vec3>{{0, 0, 0}, {2, 0, 0}, {-3, 5, 7}}));
  EXPECT_EQ(s.normals, (std::vector<vec3>{{0, 0, 1}, {0, 0, -1}, {0, 0, -1}}));
  EXPECT_EQ(s.texcoords, (std::vector<vec2>{{0, 0}, {255, 0}, {0, 128}}));
  EXPECT_EQ(s.texcoords1, (std::vector<vec2>{{1, -1}, {16384.0f / 32767.0f, 0}, {0, 0}}));
  EXPECT_TRUE(s.ignored_extensions.empty());
  Doc u;  // UNSIGNED_SHORT normalized positions: c / 65535
  u.j["extensionsUsed"] = {"KHR_mesh_quantization"};
  const int up = u.ints(std::vector<uint16_t>{0, 0, 0, 0, 65535, 0, 0, 0, 0, 65535, 0, 0}, kUShort, "VEC4", 4, true);
  u.j["accessors"][up]["type"] = "VEC3";
  u.j["bufferViews"][0]["byteStride"] = 8;
  u.triangle_mesh(up);
  EXPECT_EQ(load(u, "u.gltf").positions, kTri);
}

TEST_F(LoaderQuantization, ExtraTypesNeedTheExtension) {
  Doc d;
  const int pos = d.accessor(d.view(std::vector<int16_t>{0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, 8), kShort, 3, "VEC3");
  d.triangle_mesh(pos);
  expect_error(d, "accessor 0 (POSITION of mesh 0 primitive 0) has the wrong type: VEC3 of SHORT, expected VEC3 of "
                  "FLOAT (KHR_mesh_quantization allows it, but the file does not use that extension)");
  d.j["extensionsUsed"] = {"KHR_mesh_quantization"};
  EXPECT_EQ(load(d).positions, kTri);
  // NORMAL must be normalized, also with the extension.
  d.j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] =
      d.accessor(d.view(std::vector<int8_t>{0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0}), kByte, 3, "VEC3");
  expect_error(d, "has the wrong type: VEC3 of BYTE, expected VEC3 of FLOAT, normalized BYTE or normalized SHORT");
}

// Files that require the extensions vkrt implements load; none is ignored.
TEST_F(LoaderQuantization, RequiredSupportedExtensionsLoad) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  const json all = {"KHR_mesh_quantization", "KHR_texture_transform", "KHR_materials_emissive_strength",
                    "KHR_lights_punctual"};
  d.j["extensionsUsed"] = all;
  d.j["extensionsRequired"] = all;
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.triangle_count(), 1u);
  EXPECT_TRUE(s.ignored_extensions.empty());
}

// ---- COLOR_0 and texture coordinate sets -------------------------------------

using LoaderAttributes = LoaderTest;

// VEC3 or VEC4, FLOAT or normalized UNSIGNED_BYTE/SHORT; VEC3 has alpha 1;
// meshes without COLOR_0 get 1.
TEST_F(LoaderAttributes, Color0FormatsAndDefault) {
  Doc d;
  json& first = d.triangle_mesh(d.positions(kTri));
  first["attributes"]["COLOR_0"] = d.positions({{1, 0, 0}, {0, 1, 0}, {0, 0, 2}});  // VEC3 FLOAT, clamped to 1
  json prim = first;
  auto& prims = d.j["meshes"][0]["primitives"];
  prim["attributes"]["COLOR_0"] = d.ints(std::vector<uint8_t>{255, 0, 0, 51, 0, 255, 0, 102, 0, 0, 255, 255}, kUByte, "VEC4", 4, true);
  prims.push_back(prim);
  prim["attributes"]["COLOR_0"] = d.ints(std::vector<uint16_t>{65535, 0, 0, 0, 65535, 0, 0, 0, 65535}, kUShort, "VEC3", 3, true);
  prims.push_back(prim);
  prim["attributes"].erase("COLOR_0");
  prims.push_back(prim);
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.colors.size(), 12u);
  EXPECT_EQ(s.colors[2], vec4(0, 0, 1, 1));
  EXPECT_EQ(s.colors[3], vec4(1, 0, 0, 0.2f));
  EXPECT_EQ(s.colors[4], vec4(0, 1, 0, 0.4f));
  EXPECT_EQ(s.colors[8], vec4(0, 0, 1, 1));
  EXPECT_EQ(s.colors[9], vec4(1));
  prims.back()["attributes"]["COLOR_0"] = d.ints(std::vector<uint8_t>(12, 0), kUByte, "VEC4", 4, false);
  expect_error(d, "(COLOR_0 of mesh 0 primitive 3) has the wrong type: VEC4 of UNSIGNED_BYTE, expected VEC3 or "
                  "VEC4 of FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT");
}

TEST_F(LoaderAttributes, ArraysNobodyNeedsStayEmpty) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["attributes"]["TEXCOORD_0"] = d.vec2s({{0, 0}, {1, 0}, {0, 1}});
  prim["attributes"]["TEXCOORD_1"] = d.vec2s({{0, 0}, {1, 0}, {0, 1}});
  prim["attributes"]["NORMAL"] = d.positions(std::vector<vec3>(3, vec3(0, 0, 1)));
  prim["attributes"]["TANGENT"] = d.vec4s(std::vector<vec4>(3, vec4(1, 0, 0, 1)));
  const vkrt::Scene s = load(d);  // no texture, no normal map, no COLOR_0
  EXPECT_EQ(s.normals.size(), 3u);
  EXPECT_TRUE(s.texcoords.empty());
  EXPECT_TRUE(s.texcoords1.empty());
  EXPECT_TRUE(s.tangents.empty());
  EXPECT_TRUE(s.colors.empty());
  EXPECT_TRUE(s.warnings.empty());
}

TEST_F(LoaderAttributes, Texcoord1OnlyWhenATextureReadsSetOne) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["attributes"]["TEXCOORD_0"] = d.vec2s({{0, 0}, {1, 0}, {0, 1}});
  prim["attributes"]["TEXCOORD_1"] = d.vec2s({{0.5f, 0}, {1, 0.5f}, {0, 0.25f}});
  textured(d, 1);
  const vkrt::Scene s = load(d);
  EXPECT_TRUE(s.texcoords.empty());
  EXPECT_EQ(s.texcoords1, (std::vector<vec2>{{0.5f, 0}, {1, 0.5f}, {0, 0.25f}}));
}

// A mesh without the set a material reads: zeros there, one warning per mesh.
TEST_F(LoaderAttributes, MissingTexcoordsAreZeroWithAWarning) {
  Doc d;
  const json bare = d.triangle_mesh(d.positions(kTri));
  d.j["meshes"][0]["name"] = "hull";
  json with_uv = bare;
  with_uv["attributes"]["TEXCOORD_0"] = d.vec2s({{0.5f, 0.5f}, {1, 0}, {0, 1}});
  d.j["meshes"][0]["primitives"].push_back(with_uv);
  d.j["meshes"][0]["primitives"].push_back(bare);  // the mesh's second primitive without
  for (auto& p : d.j["meshes"][0]["primitives"]) p["material"] = 0;
  textured(d);
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.texcoords, (std::vector<vec2>{{0, 0}, {0, 0}, {0, 0}, {0.5f, 0.5f}, {1, 0}, {0, 1}, {0, 0}, {0, 0}, {0, 0}}));
  EXPECT_EQ(s.warnings, (std::vector<std::string>{"mesh 0 'hull' has no TEXCOORD_0, which material 0 'paint' reads: "
                                                  "its texture coordinates are zero there"}));
}

// ---- tangents ---------------------------------------------------------------

using LoaderTangents = LoaderTest;

// A normal-mapped material 0 for the first primitive.
void normal_mapped(Doc& d, const json& texture_info = json::object()) {
  d.j["meshes"][0]["primitives"][0]["material"] = 0;
  json info = texture_info;
  info["index"] = d.texture();
  d.j["materials"] = {{{"normalTexture", info}}};
}

// TANGENT xyz to world space by the node's linear part (not the inverse
// transpose); w kept, and flipped when the transform mirrors.
TEST_F(LoaderTangents, FileTangentsToWorldSpace) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["attributes"]["NORMAL"] = d.positions(std::vector<vec3>(3, vec3(0, 0, 1)));
  prim["attributes"]["TANGENT"] = d.vec4s({{1, 0, 0, 1}, {0.6f, 0.8f, 0, -1}, {1, 0, 0, 1}});
  prim["attributes"]["TEXCOORD_0"] = d.vec2s({{0, 0}, {1, 0}, {0, 1}});
  normal_mapped(d);
  const float h = std::sqrt(0.5f);  // 90 degrees about z, scaled 2 along the node's x
  d.j["nodes"][0].update({{"rotation", {0, 0, h, h}}, {"scale", {2, 1, 1}}});
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.tangents.size(), 3u);
  EXPECT_LT(distance(s.tangents[0], vec4(0, 1, 0, 1)), 1e-6f);
  EXPECT_LT(distance(s.tangents[1], vec4(glm::normalize(vec3(-0.8f, 1.2f, 0)), -1)), 1e-6f);
  d.j["nodes"][0]["scale"] = {-1, 1, 1};  // mirrored: corners 1 and 2 swap, w flips
  const vkrt::Scene m = load(d, "mirrored.gltf");
  ASSERT_EQ(m.tangents.size(), 3u);
  EXPECT_LT(distance(m.tangents[0], vec4(0, -1, 0, -1)), 1e-6f);
  EXPECT_LT(distance(m.tangents[2], vec4(glm::normalize(vec3(-0.8f, -0.6f, 0)), 1)), 1e-6f);
}

// §3.7.2.1: without NORMAL the file's tangents are ignored (and generated).
TEST_F(LoaderTangents, FileTangentsIgnoredWithoutNormals) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["attributes"]["TANGENT"] = d.vec4s(std::vector<vec4>(3, vec4(0, 1, 0, -1)));
  prim["attributes"]["TEXCOORD_0"] = d.vec2s({{0, 1}, {1, 1}, {0, 0}});
  normal_mapped(d);
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.tangents.size(), 3u);
  EXPECT_LT(distance(s.tangents[0], vec4(1, 0, 0, 1)), 1e-6f);
}

// Per triangle from the edge/UV deltas: the unit square mapped the usual way
// (image top at +y) has T = +x and w = +1 (bitangent cross(n, t) = +y, up
// the image); mirrored in u, T = -x and w = -1; orthogonal to each corner's
// normal; degenerate texture coordinates give a unit tangent orthogonal to
// the normal.
TEST_F(LoaderTangents, GeneratedPerTriangle) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  const float r = std::sqrt(0.5f);
  prim["attributes"]["NORMAL"] = d.positions({{0, 0, 1}, {r, 0, r}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
  prim["attributes"]["TEXCOORD_0"] = d.vec2s({{0, 1}, {1, 1}, {0, 0}, {1, 1}, {0, 1}, {1, 0}});
  normal_mapped(d);
  json degenerate = prim;
  degenerate["attributes"]["TEXCOORD_0"] = d.vec2s(std::vector<vec2>(6, vec2(0.5f)));
  d.j["meshes"][0]["primitives"].push_back(degenerate);
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.tangents.size(), 12u);
  EXPECT_LT(distance(s.tangents[0], vec4(1, 0, 0, 1)), 1e-6f);
  EXPECT_LT(distance(s.tangents[1], vec4(r, 0, -r, 1)), 1e-6f);  // orthogonal to the tilted normal
  EXPECT_LT(distance(s.tangents[3], vec4(-1, 0, 0, -1)), 1e-6f);
  for (size_t i = 6; i < 12; ++i) {
    EXPECT_NEAR(glm::length(vec3(s.tangents[i])), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(vec3(s.tangents[i]), s.normals[i]), 0.0f, 1e-6f);
    EXPECT_EQ(s.tangents[i].w, 1.0f);
  }
}

// The normal map's texture coordinates are those it samples with: its set
// and its KHR_texture_transform (a quarter turn turns the tangent).
TEST_F(LoaderTangents, GeneratedFromTheNormalMapsSetAndTransform) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["attributes"]["TEXCOORD_0"] = d.vec2s(std::vector<vec2>(3, vec2(0)));
  prim["attributes"]["TEXCOORD_1"] = d.vec2s({{0, 1}, {1, 1}, {0, 0}});
  normal_mapped(d, {{"texCoord", 1}});
  EXPECT_LT(distance(load(d).tangents[0], vec4(1, 0, 0, 1)), 1e-6f);
  d.j["materials"][0]["normalTexture"]["extensions"] = {{"KHR_texture_transform", {{"rotation", 1.57079632679}}}};
  // u' = v, v' = -u: T = dP/du' = -y, and dP/dv' = -x, so w = +1 still.
  EXPECT_LT(distance(load(d, "turned.gltf").tangents[0], vec4(0, -1, 0, 1)), 1e-6f);
}

// Tangents exist when some drawn material has a normal map: zero for the
// other triangles without TANGENT, the file's where it has them.
TEST_F(LoaderTangents, OtherTrianglesGetZeroOrTheFilesTangents) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["attributes"]["TEXCOORD_0"] = d.vec2s({{0, 1}, {1, 1}, {0, 0}});
  json plain = prim, with_tangents = prim;
  normal_mapped(d);
  plain["material"] = 1;
  with_tangents["material"] = 1;
  with_tangents["attributes"]["NORMAL"] = d.positions(std::vector<vec3>(3, vec3(0, 0, 1)));
  with_tangents["attributes"]["TANGENT"] = d.vec4s(std::vector<vec4>(3, vec4(0, 1, 0, -1)));
  d.j["meshes"][0]["primitives"].push_back(plain);
  d.j["meshes"][0]["primitives"].push_back(with_tangents);
  d.j["materials"].push_back(json::object());
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.tangents.size(), 9u);
  EXPECT_LT(distance(s.tangents[0], vec4(1, 0, 0, 1)), 1e-6f);
  EXPECT_EQ(s.tangents[3], vec4(0.0f));
  EXPECT_EQ(s.tangents[6], vec4(0, 1, 0, -1));
}

// ---- morph targets -------------------------------------------------------------

using LoaderMorph = LoaderTest;

// §3.7.2.2: attributes + sum of weight * target, with node.weights, else
// mesh.weights; NORMAL targets too.
TEST_F(LoaderMorph, DefaultWeightsAreApplied) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["attributes"]["NORMAL"] = d.positions(std::vector<vec3>(3, vec3(0, 0, 1)));
  prim["targets"] = {{{"POSITION", d.positions(std::vector<vec3>(3, vec3(0, 0, 2)))}},
                     {{"POSITION", d.positions({{4, 0, 0}, {0, 0, 0}, {0, 0, 0}})},
                      {"NORMAL", d.positions(std::vector<vec3>(3, vec3(2, 0, -1)))}}};
  d.j["meshes"][0]["weights"] = {0.5, 0.25};
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.positions, (std::vector<vec3>{{1, 0, 1}, {1, 0, 1}, {0, 1, 1}}));
  EXPECT_LT(glm::distance(s.normals[0], glm::normalize(vec3(0.5f, 0, 0.75f))), 1e-6f);
  d.j["nodes"][0]["weights"] = {0, 0};  // the node's weights win
  EXPECT_EQ(load(d, "node.gltf").positions, kTri);
  d.j["nodes"][0]["weights"] = {1};
  expect_error(d, "mesh 0 primitive 0 has 2 morph targets, but node 0 has 1 weights");
}

TEST_F(LoaderMorph, TexcoordAndColorTargetsAreListed) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["attributes"]["COLOR_0"] = d.vec4s(std::vector<vec4>(3, vec4(1)));
  prim["targets"] = {{{"COLOR_0", d.vec4s(std::vector<vec4>(3, vec4(-1)))}}};
  d.j["meshes"][0]["weights"] = {1.0};
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.colors[0], vec4(1));
  EXPECT_TRUE(has(s.ignored_features, "1 mesh has TEXCOORD or COLOR morph targets with a weight")) << s.ignored_features.size();
  d.j["meshes"][0]["weights"] = {0.0};  // no weight: nothing to say
  EXPECT_TRUE(load(d, "zero.gltf").ignored_features.empty());
}

TEST_F(LoaderMorph, TargetOfAnAbsentAttributeIsAnError) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["targets"] = {{{"NORMAL", d.positions(std::vector<vec3>(3, vec3(0)))}}};
  d.j["meshes"][0]["weights"] = {1.0};
  expect_error(d, "morph target 0 of mesh 0 primitive 0 has NORMAL, but the primitive has none");
}

}  // namespace
