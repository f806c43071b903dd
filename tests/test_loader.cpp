// glTF loader tests: the shared scenes against their manifest, the Cornell
// box, malformed files (each one clear vkrt::Error that starts with the
// path), and topology, index, transform, attribute and material cases built
// here as small .gltf files with base64 buffers.
#include <cmath>
#include <limits>

#include "test_loader_doc.hpp"

namespace {

using namespace loader_test;

// ---- the shared scenes against ../shared/scenes/manifest.json -------------

struct SharedScene {
  std::string name, path;
  json entry;
};
void PrintTo(const SharedScene& s, std::ostream* os) { *os << s.path; }

std::vector<SharedScene> shared_scenes() {
  const fs::path manifest = fs::path(VKRT_SHARED_SCENES) / "manifest.json";
  std::ifstream f(manifest);
  const json m = f ? json::parse(f, nullptr, false) : json();
  if (!m.is_array() || m.empty()) return {{"absent", "", json()}};
  std::vector<SharedScene> out;
  for (const auto& e : m) {
    std::string name = e.value("folder", "") + "_" + fs::path(e.value("file", "")).stem().string();
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    const fs::path path = fs::path(VKRT_SHARED_SCENES) / e.value("folder", "") / e.value("file", "");
    out.push_back({name, path.string(), e});
  }
  return out;
}

class GltfSharedScene : public ::testing::TestWithParam<SharedScene> {};

TEST_P(GltfSharedScene, MatchesManifest) {
  const SharedScene& p = GetParam();
  if (p.path.empty())
    GTEST_SKIP() << "../shared/scenes absent: no manifest at " << VKRT_SHARED_SCENES "/manifest.json";
  const vkrt::Scene s = vkrt::load_gltf(p.path);
  // scene_triangles counts degenerate triangles too; only non-finite ones drop.
  EXPECT_EQ(s.triangle_count(), p.entry.at("scene_triangles").get<uint32_t>());
  EXPECT_EQ(s.dropped_nonfinite, 0u);
  EXPECT_EQ(s.mesh_instances, p.entry.at("mesh_instances").get<uint32_t>());
  const auto lo = p.entry.at("bounds_min").get<std::vector<double>>();
  const auto hi = p.entry.at("bounds_max").get<std::vector<double>>();
  const double tol = 1e-4 * std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const vkrt::Bounds b = s.bounds();
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(b.lo[a], lo[size_t(a)], tol) << "axis " << a;
    EXPECT_NEAR(b.hi[a], hi[size_t(a)], tol) << "axis " << a;
  }
  const auto materials = p.entry.at("materials").get<size_t>();  // + a default one
  EXPECT_GE(s.materials.size(), std::max<size_t>(materials, 1));
  EXPECT_LE(s.materials.size(), materials + 1);
  EXPECT_LE(s.textures.size(), p.entry.at("textures").get<size_t>());
  EXPECT_EQ(s.material_ids.size(), s.triangle_count());
  for (uint32_t m : s.material_ids) ASSERT_LT(m, s.materials.size());
  EXPECT_TRUE(s.normals.empty() || s.normals.size() == s.positions.size());
  EXPECT_TRUE(s.texcoords.empty() || s.texcoords.size() == s.positions.size());
  EXPECT_TRUE(s.texcoords1.empty() || s.texcoords1.size() == s.positions.size());
  EXPECT_TRUE(s.tangents.empty() || s.tangents.size() == s.positions.size());
  EXPECT_TRUE(s.colors.empty() || s.colors.size() == s.positions.size());
  for (const auto& t : s.textures) EXPECT_EQ(t.rgba8.size(), size_t(t.width) * t.height * 4);
  // The manifest's scenes use no glTF extension, no texture fails to decode.
  EXPECT_TRUE(s.ignored_extensions.empty());
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  for (const auto& t : s.tangents)  // unit with w = +-1, or zero (a material without a normal map)
    ASSERT_TRUE(t == vec4(0.0f) || (std::abs(glm::length(vec3(t)) - 1.0f) < 1e-5f && std::abs(t.w) == 1.0f))
        << t.x << " " << t.y << " " << t.z << " " << t.w;
}

INSTANTIATE_TEST_SUITE_P(Manifest, GltfSharedScene, ::testing::ValuesIn(shared_scenes()),
                         [](const auto& info) { return info.param.name; });

// ---- the Cornell box (tools/make-cornell-box.py) ---------------------------

TEST(LoaderCornellBox, Loads) {
  const vkrt::Scene s = vkrt::load_gltf(VKRT_SOURCE_DIR "/scenes/cornell_box.gltf");
  // 5 room quads, the light quad and 5 faces per block: 16 quads.
  EXPECT_EQ(s.triangle_count(), 32u);
  EXPECT_EQ(s.mesh_instances, 4u);
  EXPECT_EQ(s.materials.size(), 4u);  // white, red, green, light; no default
  EXPECT_TRUE(s.normals.empty());
  EXPECT_TRUE(s.texcoords.empty());
  EXPECT_TRUE(s.textures.empty());
  const vkrt::Bounds b = s.bounds();
  EXPECT_NEAR(b.lo.x, 0.0f, 1e-6f);
  EXPECT_NEAR(b.hi.x, 0.556f, 1e-6f);
  EXPECT_NEAR(b.hi.y, 0.5488f, 1e-6f);
  EXPECT_NEAR(b.hi.z, 0.5592f, 1e-6f);
  // The floor (first two triangles) faces up, into the room.
  for (int t = 0; t < 2; ++t) {
    const vec3* p = &s.positions[size_t(3 * t)];
    EXPECT_GT(glm::cross(p[1] - p[0], p[2] - p[0]).y, 0.0f);
  }
  ASSERT_EQ(s.cameras.size(), 1u);
  const vkrt::Camera& camera = s.cameras[0].camera;
  EXPECT_NEAR(glm::distance(camera.position, vec3(0.278f, 0.273f, -0.8f)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(camera.forward, vec3(0, 0, 1)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(camera.up, vec3(0, 1, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(camera.yfov, 2.0f * std::atan(12.5f / 35.0f), 1e-5f);  // 35 mm lens, 25 mm film
}

// ---- malformed files: one clear error each ---------------------------------

using LoaderErrors = LoaderTest;

TEST_F(LoaderErrors, UnreadableFile) {
  expect_error((dir_ / "nonexistent.gltf").string(), "cannot read");
  expect_error(write("empty.gltf", ""), "empty");
  expect_error(write("text.glb", "{}"), "magic");
}

TEST_F(LoaderErrors, BadJson) {
  expect_error(write("bad.gltf", R"({"asset": {"version": "2.0"}, "nodes": [)"), "parse error");
}

TEST_F(LoaderErrors, AccessorOutOfRange) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  d.j["accessors"][0]["count"] = 40;  // 480 bytes from a 36-byte view
  expect_error(d, "reads bytes [0, 480) beyond its buffer view of 36 bytes");
  d.j["accessors"][0]["count"] = 3;
  d.j["accessors"][0]["byteOffset"] = 4;
  expect_error(d, "beyond its buffer view");
}

TEST_F(LoaderErrors, BufferViewBeyondBuffer) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  d.j["bufferViews"][0]["byteOffset"] = 8;
  expect_error(d, "beyond buffer 0");
}

TEST_F(LoaderErrors, IndexBeyondVertexCount) {
  Doc d;
  d.triangle_mesh(d.positions(kTri), d.indices(std::vector<uint16_t>{0, 1, 7}));
  expect_error(d, "element 2 is index 7, beyond the vertex count 3");
}

TEST_F(LoaderErrors, MissingBufferFile) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  json doc = json::parse(d.text());
  doc["buffers"][0]["uri"] = "nonexistent.bin";
  expect_error(write("bad.gltf", doc.dump()), "nonexistent.bin");
}

// ---- hostile files: URIs confined to the scene's folder, required extensions

using LoaderConfinement = LoaderTest;

// A one-triangle scene whose buffer is the file `uri` (written at `where`,
// relative to the test folder, with the triangle's 36 bytes).
std::string external_buffer_scene(Doc& d, const std::string& uri) {
  d.triangle_mesh(d.positions(kTri));
  json doc = json::parse(d.text());
  doc["buffers"][0]["uri"] = uri;
  return doc.dump();
}

TEST_F(LoaderConfinement, UrisLeavingTheFolderAreRefusedAndNamed) {
  fs::create_directories(dir_ / "scene");
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  write("outside.bin", d.bin);  // beside the scene's folder: its bytes would be a valid triangle
  const std::string outside = (dir_ / "outside.bin").string();
  struct Case {
    std::string uri, message;
  } cases[] = {{"../outside.bin", "resolves outside the scene's folder"},
               {"sub/../../outside.bin", "resolves outside the scene's folder"},
               {"%2E%2E/outside.bin", "resolves outside the scene's folder"},
               {outside, "is an absolute path"},
               {"file://" + outside, "URI scheme 'file:'"},
               {"http://example.com/x.bin", "URI scheme 'http:'"}};
  for (const Case& c : cases) {
    Doc scene;
    const std::string path = write("scene/scene.gltf", external_buffer_scene(scene, c.uri));
    try {
      vkrt::load_gltf(path);
      ADD_FAILURE() << "loaded " << c.uri;
    } catch (const vkrt::Error& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(path + ": buffer 0's URI '", 0), 0u) << m;
      EXPECT_NE(m.find(c.uri.substr(0, 20)), std::string::npos) << m;
      EXPECT_NE(m.find(c.message), std::string::npos) << m;
    }
  }
  // --allow-external-paths reads the relative and absolute ones.
  for (const std::string& uri : {std::string("../outside.bin"), outside}) {
    Doc scene;
    const std::string path = write("scene/scene.gltf", external_buffer_scene(scene, uri));
    EXPECT_EQ(vkrt::load_gltf(path, {true}).triangle_count(), 1u) << uri;
  }
  // Inside the folder, also through a subfolder and '..' that stays inside.
  write("scene/data.bin", d.bin);
  fs::create_directories(dir_ / "scene/sub");
  for (const std::string& uri : {std::string("data.bin"), std::string("sub/../data.bin"), std::string("./data.bin")}) {
    Doc scene;
    EXPECT_EQ(vkrt::load_gltf(write("scene/scene.gltf", external_buffer_scene(scene, uri))).triangle_count(), 1u)
        << uri;
  }
}

TEST_F(LoaderConfinement, SymlinksPointingOutsideAreRefused) {
  fs::create_directories(dir_ / "scene");
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  write("outside.bin", d.bin);
  fs::create_symlink(dir_ / "outside.bin", dir_ / "scene/link.bin");
  Doc scene;
  const std::string path = write("scene/scene.gltf", external_buffer_scene(scene, "link.bin"));
  expect_error(path, "link.bin' resolves outside the scene's folder");
  fs::create_directory_symlink(dir_, dir_ / "scene/up");
  Doc scene2;
  expect_error(write("scene/scene.gltf", external_buffer_scene(scene2, "up/outside.bin")),
               "resolves outside the scene's folder");
}

TEST_F(LoaderConfinement, ImageUrisAreConfinedToo) {
  fs::create_directories(dir_ / "scene");
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["material"] = 0;
  d.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  d.j["textures"] = {{{"source", 0}}};
  d.j["images"] = {{{"uri", "../secret.png"}}};
  expect_error(write("scene/scene.gltf", d.text()), "image 0's URI '../secret.png' resolves outside");
}

// tinygltf also looks for a missing file in the working directory; vkrt does not.
TEST_F(LoaderConfinement, TheWorkingDirectoryIsNotSearched) {
  fs::create_directories(dir_ / "scene");
  fs::create_directories(dir_ / "cwd");
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  write("cwd/data.bin", d.bin);
  Doc scene;
  const std::string path = write("scene/scene.gltf", external_buffer_scene(scene, "data.bin"));
  const fs::path before = fs::current_path();
  fs::current_path(dir_ / "cwd");
  try {
    vkrt::load_gltf(path);
    ADD_FAILURE() << "read data.bin from the working directory";
  } catch (const vkrt::Error& e) {
    EXPECT_NE(std::string(e.what()).find("data.bin"), std::string::npos) << e.what();
  }
  fs::current_path(before);
}

TEST_F(LoaderConfinement, DataUrisMustHoldTheirByteLengthBeforeDecoding) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  json doc = json::parse(d.text());
  doc["buffers"][0]["byteLength"] = 2147483648u;  // 2 GiB claimed by a 48-character payload
  expect_error(write("big.gltf", doc.dump()), "holds 36 bytes where the buffer's byteLength says 2147483648");
  doc["buffers"][0]["byteLength"] = 36;
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAAA";
  expect_error(write("odd.gltf", doc.dump()), "not a multiple of 4");
}

TEST_F(LoaderConfinement, RequiredExtensionsVkrtLacksAreRefused) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  d.j["extensionsUsed"] = {"KHR_draco_mesh_compression", "KHR_materials_sheen"};
  d.j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  expect_error(d, "requires the glTF extension KHR_draco_mesh_compression, which vkrt does not implement");
  d.j.erase("extensionsRequired");
  vkrt::Scene s = load(d);
  EXPECT_EQ(s.triangle_count(), 1u);
  EXPECT_EQ(s.ignored_extensions, (std::vector<std::string>{"KHR_draco_mesh_compression", "KHR_materials_sheen"}));
}

TEST_F(LoaderErrors, BufferViewIndexOutOfRange) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  d.j["accessors"][0]["bufferView"] = 9;
  expect_error(d, "missing buffer view 9");
}

TEST_F(LoaderErrors, MissingReferencesAndCycles) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  prim["attributes"]["POSITION"] = 42;
  expect_error(d, "missing accessor 42 (POSITION of mesh 0 primitive 0)");
  prim["attributes"]["POSITION"] = 0;
  d.j["bufferViews"][0]["buffer"] = 3;
  expect_error(d, "missing buffer 3");
  d.j["bufferViews"][0]["buffer"] = 0;
  d.j["nodes"][0]["mesh"] = 5;
  expect_error(d, "missing mesh 5");
  d.j["nodes"][0]["mesh"] = 0;
  d.j["nodes"][0]["children"] = {0};  // a cycle
  expect_error(d, "reached twice");
}

TEST_F(LoaderErrors, WrongAccessorType) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  d.j["accessors"][0]["componentType"] = 5123;  // POSITION must be float
  expect_error(d, "wrong type: VEC3 of UNSIGNED_SHORT, expected VEC3 of FLOAT");
  d.j["accessors"][0]["componentType"] = 5126;
  // glTF 2.0 core: UNSIGNED_BYTE texture coordinates must be normalized.
  json& prim = d.j["meshes"][0]["primitives"][0];
  prim["attributes"]["TEXCOORD_0"] = d.ints(std::vector<uint8_t>{0, 0, 255, 0, 0, 255}, kUByte, "VEC2", 2, false);
  prim["material"] = 0;
  d.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", d.texture()}}}}}}};
  expect_error(d, "wrong type: VEC2 of UNSIGNED_BYTE, expected VEC2 of FLOAT, normalized UNSIGNED_BYTE or "
                  "normalized UNSIGNED_SHORT (KHR_mesh_quantization allows it");
}

// ---- geometry ---------------------------------------------------------------

using LoaderGeometry = LoaderTest;

TEST_F(LoaderGeometry, NonFiniteTrianglesDropped) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Doc d;
  d.triangle_mesh(d.positions({{0, 0, 0}, {nan, 0, 0}, {0, 1, 0},  // NaN
                               {0, 0, 1}, {1, 0, 1}, {0, 1, 1},    // kept
                               {0, 0, 2}, {2e18f, 0, 2}, {0, 1, 2}}));  // huge
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.dropped_nonfinite, 2u);
  EXPECT_EQ(s.positions, (std::vector<vec3>{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}));
  EXPECT_EQ(s.material_ids.size(), 1u);
}

TEST_F(LoaderGeometry, StripAndFanTriangles) {
  const std::vector<vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}};
  auto tris = [&](std::initializer_list<int> ids) {
    std::vector<vec3> out;
    for (int i : ids) out.push_back(v[size_t(i)]);
    return out;
  };
  Doc strip;
  strip.triangle_mesh(strip.positions(v), -1, 5);  // glTF 2.0 §3.7.2.1 topology types
  EXPECT_EQ(load(strip, "strip.gltf").positions, tris({0, 1, 2, 1, 3, 2, 2, 3, 4}));
  Doc fan;
  fan.triangle_mesh(fan.positions(v), -1, 6);
  EXPECT_EQ(load(fan, "fan.gltf").positions, tris({1, 2, 0, 2, 3, 0, 3, 4, 0}));
}

TEST_F(LoaderGeometry, IndexTypesAgree) {
  const std::vector<vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}};
  const std::vector<uint32_t> ids = {0, 1, 2, 2, 1, 3, 3, 0, 1};
  std::vector<vec3> expanded;
  for (uint32_t i : ids) expanded.push_back(v[i]);
  Doc plain, u8, u16, u32;
  plain.triangle_mesh(plain.positions(expanded));
  u8.triangle_mesh(u8.positions(v), u8.indices(std::vector<uint8_t>(ids.begin(), ids.end())));
  u16.triangle_mesh(u16.positions(v), u16.indices(std::vector<uint16_t>(ids.begin(), ids.end())));
  u32.triangle_mesh(u32.positions(v), u32.indices(ids));
  EXPECT_EQ(load(plain, "plain.gltf").positions, expanded);
  EXPECT_EQ(load(u8, "u8.gltf").positions, expanded);
  EXPECT_EQ(load(u16, "u16.gltf").positions, expanded);
  EXPECT_EQ(load(u32, "u32.gltf").positions, expanded);
}

TEST_F(LoaderGeometry, InterleavedStrideAndOffsets) {
  // POSITION and NORMAL interleaved, 24-byte stride, after 8 bytes of padding.
  std::vector<float> data = {9, 9};
  for (const vec3& p : kTri) data.insert(data.end(), {p.x, p.y, p.z, 0, 0, 1});
  Doc d;
  const int view = d.view(data.data(), data.size() * 4, 24);
  const int pos = d.accessor(view, 5126, 3, "VEC3", 8);
  json& prim = d.triangle_mesh(pos);
  prim["attributes"]["NORMAL"] = d.accessor(view, 5126, 3, "VEC3", 20);
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.positions, kTri);
  EXPECT_EQ(s.normals, (std::vector<vec3>(3, vec3(0, 0, 1))));
}

TEST_F(LoaderGeometry, HierarchyTrsParentMatrixChild) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  const float h = std::sqrt(0.5f);  // 90 degrees about z
  d.j["nodes"][0].update({{"translation", {1, 2, 3}}, {"rotation", {0, 0, h, h}}, {"scale", {2, 2, 2}},
                          {"children", {1}}});
  d.push("nodes", {{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1}}});
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.triangle_count(), 2u);
  EXPECT_EQ(s.mesh_instances, 2u);
  // Parent first: T R S p; then the child: T R S M p with M a +x shift.
  const std::vector<vec3> want = {{1, 2, 3}, {1, 4, 3}, {-1, 2, 3}, {1, 4, 3}, {1, 6, 3}, {-1, 4, 3}};
  for (size_t i = 0; i < want.size(); ++i)
    EXPECT_NEAR(glm::distance(s.positions[i], want[i]), 0.0f, 1e-5f) << "corner " << i;
}

TEST_F(LoaderGeometry, NormalsUseInverseTranspose) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  const float r = std::sqrt(0.5f);
  prim["attributes"]["NORMAL"] = d.positions(std::vector<vec3>(3, vec3(r, r, 0)));
  d.j["nodes"][0]["scale"] = {1, 2, 1};
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.normals.size(), 3u);
  EXPECT_NEAR(glm::distance(s.normals[0], glm::normalize(vec3(1, 0.5f, 0))), 0.0f, 1e-6f);
}

// One primitive with normals, one without: the scene keeps the normals,
// zero for the second primitive's triangle (shaded with its geometric normal).
TEST_F(LoaderGeometry, NormalsOfSomeMeshesOnlyAreKept) {
  Doc d;
  json prim = {{"attributes", {{"POSITION", d.positions(kTri)}, {"NORMAL", d.positions(std::vector<vec3>(3, vec3(0, 0, 1)))}}}};
  json bare = {{"attributes", {{"POSITION", d.positions(kTri)}}}};
  const int mesh = d.push("meshes", {{"primitives", {prim, bare}}});
  d.j["scenes"] = {{{"nodes", {d.push("nodes", {{"mesh", mesh}})}}}};
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.triangle_count(), 2u);
  ASSERT_EQ(s.normals.size(), 6u);
  EXPECT_EQ(s.normals[0], vec3(0, 0, 1));
  EXPECT_EQ(s.normals[5], vec3(0));
}

TEST_F(LoaderGeometry, NegativeScaleFlipsWinding) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  d.j["nodes"][0]["scale"] = {-1, 1, 1};
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.positions, (std::vector<vec3>{{0, 0, 0}, {0, 1, 0}, {-1, 0, 0}}));
  const vec3* p = s.positions.data();
  EXPECT_GT(glm::cross(p[1] - p[0], p[2] - p[0]).z, 0.0f);  // still facing +z
}

TEST_F(LoaderGeometry, PointsAndLinesSkipped) {
  Doc d;
  const int pos = d.positions(kTri);
  const json tri = d.triangle_mesh(pos);
  json lines = tri, points = tri;
  lines["mode"] = 1;
  points["mode"] = 0;
  d.j["meshes"][0]["primitives"] = {lines, tri, points};
  const vkrt::Scene s = load(d);
  EXPECT_EQ(s.skipped_points_lines, 2u);
  EXPECT_EQ(s.positions, kTri);
}

TEST_F(LoaderGeometry, NoScenesUsesRootNodes) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  d.j.erase("scenes");
  d.j["nodes"] = {{{"children", {2}}}, {{"mesh", 0}, {"translation", {0, 0, 1}}}, {{"mesh", 0}}};
  const vkrt::Scene s = load(d);  // roots 0 and 1; node 2 is node 0's child
  ASSERT_EQ(s.triangle_count(), 2u);
  EXPECT_EQ(s.positions[0].z, 0.0f);
  EXPECT_EQ(s.positions[3].z, 1.0f);
}

TEST_F(LoaderGeometry, FirstPerspectiveCamera) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  const float h = std::sqrt(0.5f);  // 90 degrees about y: -z turns to -x
  const json ortho = {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}};
  d.j["cameras"] = {{{"type", "orthographic"}, {"orthographic", ortho}},
                    {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}}};
  d.j["nodes"][0]["children"] = {1};
  d.push("nodes", {{"camera", 0}});
  d.push("nodes", {{"camera", 1}, {"translation", {4, 5, 6}}, {"rotation", {0, h, 0, h}}});
  d.push("nodes", {{"camera", 1}});
  d.j["scenes"][0]["nodes"] = {0, 2, 3};
  const vkrt::Scene s = load(d);
  // The orthographic camera is left out; the perspective one, used by two
  // nodes, is there twice, in node order.
  ASSERT_EQ(s.cameras.size(), 2u);
  const vkrt::Camera& first = s.cameras[0].camera;
  EXPECT_EQ(first.position, vec3(4, 5, 6));
  EXPECT_NEAR(glm::distance(first.forward, vec3(-1, 0, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(first.up, vec3(0, 1, 0)), 0.0f, 1e-6f);
  EXPECT_FLOAT_EQ(first.yfov, 0.5f);
  EXPECT_EQ(s.cameras[1].camera.position, vec3(0, 0, 0));
}

TEST_F(LoaderGeometry, MaterialsTexturesAndTexcoords) {
  Doc d;
  json& prim = d.triangle_mesh(d.positions(kTri));
  const std::vector<glm::vec2> uv = {{0, 0}, {1, 0}, {0, 1}};
  prim["attributes"]["TEXCOORD_0"] = d.accessor(d.view(uv.data(), 24), 5126, 3, "VEC2");
  json untextured = prim;
  prim["material"] = 1;  // the other primitive has none: the default material
  d.j["meshes"][0]["primitives"].push_back(untextured);
  d.j["images"] = {{{"uri", kPng2x1}}};
  d.j["samplers"] = {{{"wrapS", 33071}, {"wrapT", 33648}}};
  d.j["textures"] = {{{"source", 0}}, {{"source", 0}, {"sampler", 0}}};  // texture 0 unused
  d.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}}}},
                      {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}}};
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.materials.size(), 3u);  // two from the file, then the default
  EXPECT_EQ(s.materials[0].base_color, glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(s.materials[1].base_color_texture.texture, 0);
  EXPECT_EQ(s.materials[2].base_color, glm::vec4(1));
  EXPECT_EQ(s.material_ids, (std::vector<uint32_t>{1, 2}));
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].width, 2u);
  EXPECT_EQ(s.textures[0].rgba8, (std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255}));
  EXPECT_EQ(s.textures[0].wrap_s, 33071);
  EXPECT_EQ(s.textures[0].wrap_t, 33648);
  EXPECT_EQ(s.texcoords.size(), 6u);
  // Without a textured material the texture coordinates are dropped.
  d.j["meshes"][0]["primitives"][0]["material"] = 0;
  EXPECT_TRUE(load(d, "untextured.gltf").texcoords.empty());
}

TEST_F(LoaderGeometry, TextureToRgba8) {
  Doc d;
  d.triangle_mesh(d.positions(kTri))["material"] = 0;
  d.j["images"] = {{{"uri", kPngGrey16}}};
  d.j["textures"] = {{{"source", 0}}};
  d.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  const vkrt::Scene s = load(d);
  ASSERT_EQ(s.textures.size(), 1u);  // grey to RGB, 16 bits to 8 (the high byte)
  EXPECT_EQ(s.textures[0].rgba8, (std::vector<uint8_t>{128, 128, 128, 255}));
  EXPECT_EQ(s.textures[0].wrap_s, 10497);  // no sampler: REPEAT
  EXPECT_EQ(s.textures[0].mag_filter, -1);  // unset
}

TEST_F(LoaderGeometry, BinaryGlb) {
  Doc d;
  d.triangle_mesh(d.positions(kTri));
  d.j["buffers"] = {{{"byteLength", d.bin.size()}}};
  std::string text = d.j.dump(), bin = d.bin;
  while (text.size() % 4) text += ' ';
  auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const std::string glb = "glTF" + u32(2) + u32(uint32_t(28 + text.size() + bin.size())) +
                          u32(uint32_t(text.size())) + "JSON" + text + u32(uint32_t(bin.size())) +
                          std::string("BIN\0", 4) + bin;
  EXPECT_EQ(vkrt::load_gltf(write("tri.glb", glb)).positions, kTri);
}

}  // namespace
