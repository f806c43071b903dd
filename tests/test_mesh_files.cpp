// OBJ and PLY input (scene/mesh_files.hpp): a scene written by the test in
// each format loads to the glTF version's triangles bit for bit; polygons,
// normals, materials and texture coordinates; malformed files give one
// error naming the file and the problem.
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "check.hpp"
#include "image/image.hpp"
#include "scene/default_scene.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/load_scene.hpp"
#include "scene/mesh_files.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using test::temp_path;

std::string write_file(const std::string& name, const std::string& bytes) {
  std::string path = temp_path(name);
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string g9(float v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", double(v));
  return b;
}

// Three vertices per triangle, written so that they read back as the same floats.
std::string to_obj(const Scene& s, bool with_normals) {
  std::string out = "# written by test_mesh_files\no scene\n";
  for (const glm::vec3& p : s.positions) out += "v " + g9(p.x) + " " + g9(p.y) + " " + g9(p.z) + "\n";
  if (with_normals)
    for (const glm::vec3& n : s.normals) out += "vn " + g9(n.x) + " " + g9(n.y) + " " + g9(n.z) + "\n";
  for (uint32_t t = 0; t < s.triangle_count(); ++t) {
    out += "f";
    for (int k = 1; k <= 3; ++k) {
      std::string i = std::to_string(3 * t + k);
      out += " " + (with_normals ? i + "//" + i : i);
    }
    out += "\n";
  }
  return out;
}

template <class T>
void put(std::string& out, T v, bool big) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

// format: "ascii", "binary_little_endian", "binary_big_endian". Vertices
// get an extra property and faces an extra list, which must be read past.
std::string to_ply(const Scene& s, const std::string& format) {
  const uint32_t n = uint32_t(s.positions.size()), f = s.triangle_count();
  std::string out = "ply\nformat " + format + " 1.0\ncomment written by test_mesh_files\nelement vertex " +
                    std::to_string(n) +
                    "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar quality\n"
                    "element face " + std::to_string(f) +
                    "\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\nend_header\n";
  const bool big = format == "binary_big_endian";
  for (const glm::vec3& p : s.positions) {
    if (format == "ascii") out += g9(p.x) + " " + g9(p.y) + " " + g9(p.z) + " 7\n";
    else put(out, p.x, big), put(out, p.y, big), put(out, p.z, big), put(out, uint8_t(7), big);
  }
  for (uint32_t t = 0; t < f; ++t) {
    if (format == "ascii") {
      out += "3 " + std::to_string(3 * t) + " " + std::to_string(3 * t + 1) + " " + std::to_string(3 * t + 2) + " 2 0.5 0.25\n";
    } else {
      put(out, uint8_t(3), big);
      for (int k = 0; k < 3; ++k) put(out, int32_t(3 * t + k), big);
      put(out, uint8_t(2), big), put(out, 0.5f, big), put(out, 0.25f, big);
    }
  }
  return out;
}

void expect_same_triangles(const Scene& got, const Scene& want, const std::string& what) {
  ASSERT_EQ(got.triangle_count(), want.triangle_count()) << what;
  for (size_t i = 0; i < want.positions.size(); ++i)
    ASSERT_EQ(got.positions[i], want.positions[i]) << what << ": corner " << i;
}

// The scene of a glTF file as OBJ and as PLY in its three encodings: the
// same triangles, in the same order, bit for bit.
void check_round_trip(const Scene& gltf, const std::string& name) {
  Scene obj = load_scene(write_file("mesh/" + name + ".obj", to_obj(gltf, false)));
  expect_same_triangles(obj, gltf, name + ".obj");
  EXPECT_EQ(obj.dropped_nonfinite, 0u);
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    Scene ply = load_scene(write_file("mesh/" + name + "_" + format + ".PLY", to_ply(gltf, format)));
    expect_same_triangles(ply, gltf, name + " " + format);
  }
  if (!gltf.normals.empty()) {
    Scene with = load_scene(write_file("mesh/" + name + "_n.obj", to_obj(gltf, true)));
    ASSERT_EQ(with.normals.size(), gltf.normals.size());
    for (size_t i = 0; i < gltf.normals.size(); ++i)
      if (glm::length(gltf.normals[i]) > 0.5f)
        ASSERT_LT(glm::distance(with.normals[i], gltf.normals[i]), 1e-6f) << name << " normal " << i;
  }
}

TEST(MeshFiles, DefaultSceneAsObjAndPlyHasTheSameTriangles) { check_round_trip(load_default_scene(), "default"); }

TEST(MeshFiles, SharedScenesAsObjAndPlyHaveTheSameTriangles) {
  if (!test::shared_scenes_present()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  for (const char* file : {"stanford-bunny/stanford-bunny.glb", "khronos-Duck/Duck.glb"}) {
    SCOPED_TRACE(file);
    check_round_trip(load_gltf(test::shared_scenes_dir() + "/" + file), std::filesystem::path(file).stem().string());
  }
}

// Polygons are fans from their first corner; lines and points are skipped
// and counted; NaN and huge vertices drop their triangles.
TEST(MeshFiles, PolygonsLinesAndBadVertices) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv nan 0 0\nv 2e18 0 0\n"
                          "f 1 2 3 4\nf 1 2 5\nf 1 6 2\nl 1 2\np 3\n";
  Scene s = load_scene(write_file("mesh/quad.obj", obj));
  ASSERT_EQ(s.triangle_count(), 2u);
  EXPECT_EQ(s.positions[3], glm::vec3(0, 0, 0));
  EXPECT_EQ(s.positions[4], glm::vec3(1, 1, 0));
  EXPECT_EQ(s.positions[5], glm::vec3(0, 1, 0));
  EXPECT_EQ(s.dropped_nonfinite, 2u);
  EXPECT_EQ(s.skipped_points_lines, 2u);
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 5\nproperty double x\nproperty double y\n"
                          "property double z\nproperty float nx\nproperty float ny\nproperty float nz\n"
                          "element face 3\nproperty list uchar uint vertex_index\nend_header\n"
                          "0 0 0 0 0 2\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\nnan 0 0 0 0 1\n4 0 1 2 3\n3 0 1 4\n2 0 1\n";
  Scene p = load_scene(write_file("mesh/quad.ply", ply));
  ASSERT_EQ(p.triangle_count(), 2u);
  EXPECT_EQ(p.positions[5], glm::vec3(0, 1, 0));
  EXPECT_EQ(p.dropped_nonfinite, 1u);
  EXPECT_EQ(p.skipped_points_lines, 1u);
  ASSERT_EQ(p.normals.size(), 6u);
  EXPECT_EQ(p.normals[0], glm::vec3(0, 0, 1)) << "normals are made unit";
  // The default material of these formats is white and dielectric.
  ASSERT_EQ(p.materials.size(), 1u);
  EXPECT_EQ(p.materials[0].metallic, 0.0f);
  EXPECT_EQ(s.materials.back().metallic, 0.0f);
}

// MTL: Kd, map_Kd (sRGB texture, v flipped to vkrt's top-down rows), d,
// Ke, Ns; faces without a material get the default one.
TEST(MeshFiles, ObjMaterialsAndTextures) {
  // A 2 x 1 PNG: red, then green.
  std::filesystem::create_directories(temp_path("mtl"));
  write_png_rgba8(temp_path("mtl/tex.png"), 2, 1, {0xff0000ffu, 0xff00ff00u});
  write_file("mtl/m.mtl", "newmtl red\nKd 0.8 0.1 0.1\nNs 98\n\nnewmtl glass\nKd 1 1 1\nd 0.25\nmap_Kd tex.png\n"
                          "newmtl lamp\nKd 0 0 0\nKe 4 4 4\n");
  const std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 0.25\n"
                          "f 1 2 3\nusemtl red\nf 1 2 3\nusemtl glass\nf 1/1 2/2 3/3\nusemtl lamp\nf 1 2 3\n";
  Scene s = load_scene(write_file("mtl/a.obj", obj));
  ASSERT_EQ(s.triangle_count(), 4u);
  ASSERT_EQ(s.materials.size(), 4u);  // red, glass, lamp, then the default
  EXPECT_EQ(s.material_ids[0], 3u);
  EXPECT_EQ(s.materials[3].metallic, 0.0f);
  const Material& red = s.materials[s.material_ids[1]];
  EXPECT_EQ(red.base_color, glm::vec4(0.8f, 0.1f, 0.1f, 1.0f));
  EXPECT_NEAR(red.roughness, std::sqrt(std::sqrt(2.0 / 100.0)), 1e-6);
  const Material& glass = s.materials[s.material_ids[2]];
  EXPECT_EQ(glass.alpha_mode, AlphaMode::Blend);
  EXPECT_EQ(glass.base_color.w, 0.25f);
  ASSERT_TRUE(glass.base_color_texture.used());
  const Texture& t = s.textures[size_t(glass.base_color_texture.texture)];
  EXPECT_EQ(t.width, 2u);
  EXPECT_EQ(t.rgba8[0], 255);  // red first
  EXPECT_EQ(t.rgba8[5], 255);  // then green
  ASSERT_EQ(s.texcoords.size(), 12u);
  EXPECT_EQ(s.texcoords[6], glm::vec2(0.0f, 1.0f));   // vt 0 0 is the bottom row
  EXPECT_EQ(s.texcoords[8], glm::vec2(0.0f, 0.75f));
  EXPECT_EQ(s.materials[s.material_ids[3]].emissive, glm::vec3(4.0f));
  EXPECT_TRUE(s.warnings.empty());

  // A missing texture: a warning naming it (an error with strict).
  write_file("mtl/b.mtl", "newmtl x\nmap_Kd nothere.png\n");
  Scene w = load_scene(write_file("mtl/b.obj", "mtllib b.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl x\nf 1 2 3\n"));
  ASSERT_EQ(w.warnings.size(), 1u);
  EXPECT_NE(w.warnings[0].find("texture 'nothere.png' cannot be read"), std::string::npos) << w.warnings[0];
  GltfLoadOptions strict;
  strict.strict = true;
  EXPECT_THROW(load_scene(temp_path("mtl/b.obj"), strict), Error);
}

std::string error_of(const std::string& path) {
  try {
    load_scene(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

void expect_error(const std::string& path, const std::string& problem) {
  std::string e = error_of(path);
  EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
  EXPECT_NE(e.find(problem), std::string::npos) << e;
}

TEST(MeshFiles, MalformedFilesNameTheFileAndTheProblem) {
  expect_error(write_file("bad/index.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n"), "refers to vertex 9: the file has 2");
  write_file("outside.mtl", "newmtl x\nKd 1 0 0\n");
  expect_error(write_file("bad/escape.obj", "mtllib ../outside.mtl\nv 0 0 0\n"), "leaves the OBJ's folder");
  expect_error(write_file("bad/abs.obj", "mtllib /etc/passwd\nv 0 0 0\n"), "is an absolute path");
  Scene missing = load_scene(write_file("bad/nomtl.obj", "mtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  ASSERT_EQ(missing.warnings.size(), 1u);
  EXPECT_NE(missing.warnings[0].find("material library 'none.mtl' cannot be read"), std::string::npos);

  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                           "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                           "end_header\n";
  expect_error(write_file("bad/truncated.ply", head + std::string(20, '\0')), "truncated");
  expect_error(write_file("bad/huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                                          "property float x\nproperty float y\nproperty float z\nend_header\n" +
                                              std::string(64, '\0')),
               "claims 4000000000 entries");
  expect_error(write_file("bad/noend.ply", "ply\nformat ascii 1.0\nelement vertex 0\n"), "no end_header");
  expect_error(write_file("bad/format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n"),
               "unknown format 'binary_middle_endian'");
  expect_error(write_file("bad/nox.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float y\nend_header\n1\n"),
               "lacks a property x, y or z");
  expect_error(write_file("bad/word.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                          "property float z\nend_header\n1 two 3\n"),
               "'two' in the data is not a number");
  std::string index = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n3 0 0 5\n";
  expect_error(write_file("bad/index.ply", index), "face 0 refers to vertex 5");
  expect_error(write_file("bad/magic.ply", "plx\n"), "not a PLY file");
  expect_error(write_file("bad/model.stl", "solid x\n"), "unknown scene format '.stl' (vkrt reads .gltf, .glb, .obj and .ply");
}

// Cases a review found (each crashed, hung or loaded wrongly before).
TEST(MeshFiles, HostileAndAwkwardFiles) {
  // Two vertex elements: refused (their normals could not be matched).
  expect_error(write_file("hostile/two.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                             "property float z\nelement vertex 1\nproperty float x\nproperty float y\n"
                                             "property float z\nend_header\n0 0 0\n1 1 1\n"),
               "more than one element vertex");
  // An element without properties and a count of 2^64 - 1 takes no bytes: skipped at once.
  std::string junk = "ply\nformat binary_little_endian 1.0\nelement junk 18446744073709551615\nelement vertex 3\n"
                     "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                     "property list uchar int vertex_indices\nend_header\n";
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) junk.append(reinterpret_cast<const char*>(&v), 4);
  junk += '\x03';
  for (int32_t i : {0, 1, 2}) junk.append(reinterpret_cast<const char*>(&i), 4);
  EXPECT_EQ(load_scene(write_file("hostile/junk.ply", junk)).triangle_count(), 1u);
  // List counts must be whole numbers the file can hold.
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  expect_error(write_file("hostile/half.ply", head + "2.5 0 1 2\n"), "face 0 has a list of 2.5");
  expect_error(write_file("hostile/nan.ply", head + "nan 0 1 2\n"), "not a count the file can hold");
  expect_error(write_file("hostile/many.ply", head + "200 0 1 2\n"), "not a count the file can hold");

  // An OBJ normal index whose 3 x index overflows int: no read out of bounds.
  Scene n = load_scene(write_file("hostile/n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1431655766 2//1 3//1\n"));
  ASSERT_EQ(n.triangle_count(), 1u);
  EXPECT_EQ(n.normals[0], glm::vec3(0.0f)) << "an index past the normals gives no normal";
  EXPECT_EQ(n.normals[1], glm::vec3(0, 0, 1));
  // Tabs after 'v' and CR-only lines count vertices as tinyobjloader does.
  Scene tabs = load_scene(write_file("hostile/tabs.obj", "v\t0 0 0\rv 1 0 0\rv 0 1 0\rv\tnan 0 0\rf 1 2 3\rf 1 2 4\r"));
  EXPECT_EQ(tabs.triangle_count(), 1u);
  EXPECT_EQ(tabs.dropped_nonfinite, 1u);
  // A material without Kd is white (tinyobjloader would give 0, or 0.6 with a texture).
  write_file("hostile/nokd.mtl", "newmtl shiny\nNs 50\n");
  Scene nokd = load_scene(write_file("hostile/nokd.obj", "mtllib nokd.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl shiny\nf 1 2 3\n"));
  EXPECT_EQ(nokd.materials[nokd.material_ids[0]].base_color, glm::vec4(1.0f));
  // map_Kd is relative to its MTL file's folder.
  std::filesystem::create_directories(temp_path("hostile/sub"));
  write_png_rgba8(temp_path("hostile/sub/t.png"), 1, 1, {0xff00ff00u});
  write_file("hostile/sub/m.mtl", "newmtl t\nmap_Kd t.png\n");
  Scene sub = load_scene(write_file("hostile/sub.obj", "mtllib sub/m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl t\nf 1/1 2/2 3/3\n"));
  EXPECT_TRUE(sub.warnings.empty()) << sub.warnings[0];
  EXPECT_TRUE(sub.materials[sub.material_ids[0]].base_color_texture.used());
  EXPECT_EQ(sub.materials[sub.material_ids[0]].base_color, glm::vec4(1.0f)) << "map_Kd without Kd: white";
}

// Through the command line: a PLY renders; an unknown format is one error.
TEST(MeshFiles, RenderAPlyAndRefuseAnStl) {
  std::string ply = write_file("cli/tri.ply", to_ply(load_default_scene(), "binary_little_endian"));
  auto r = test::run_vkrt("render " + ply + " --width 16 --height 16 --spp 1 -o " + temp_path("cli/tri.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("vkrt: loaded " + ply + ": 32 triangles"), std::string::npos) << r.output;
  auto stl = test::run_vkrt("render " + write_file("cli/x.stl", "solid\n") + " -o " + temp_path("cli/x.png"));
  EXPECT_EQ(stl.exit_code, 1);
  EXPECT_NE(stl.output.find("unknown scene format '.stl'"), std::string::npos) << stl.output;
}

}  // namespace
// Junk that used to "succeed" with an empty image (issue 22): bytes of
// another format under .obj or .ply, text that is no OBJ, an OBJ without
// faces, every vertex non-finite. Each is refused naming the file and why;
// --allow-empty renders a scene without triangles as before.
TEST(MeshFiles, NothingToRenderIsAnError) {
  const std::string png_bytes = std::string("\x89PNG\r\n\x1a\n", 8) + std::string(64, '\0');
  expect_error(write_file("junk/image.obj", png_bytes), "not an OBJ file (its first bytes are a PNG image)");
  expect_error(write_file("junk/image.ply", png_bytes), "not a PLY file: it does not start with 'ply' (its first bytes are a PNG image)");
  expect_error(write_file("junk/bytes.obj", std::string("v 0 0 0\n\0\0\x01\x02", 12)), "not an OBJ file (binary data)");
  expect_error(write_file("junk/readme.obj", "# vkrt\n\nvkrt renders glTF scenes.\n"),
               "not an OBJ file: line 3 starts with 'vkrt', which no OBJ statement does, and no line is a face ('f')");
  // A statement OBJ does not know beside faces is skipped, as readers do.
  EXPECT_EQ(load_scene(write_file("junk/extra.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nfoo bar\nf 1 2 3\n")).triangle_count(), 1u);

  // Loaded, but nothing to render: the loader gives the scene, the commands refuse it.
  const Scene truncated = load_scene(write_file("junk/truncated.obj", "v 0 0 0\nv 1 0 0\nv 0 1"));
  EXPECT_EQ(nothing_to_render(truncated), temp_path("junk/truncated.obj") + ": nothing to render: it has no faces ('f' lines)");
  const Scene nan = load_scene(write_file("junk/nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 inf\nf 1 2 3\nf 2 3 4\n"));
  EXPECT_EQ(nothing_to_render(nan), temp_path("junk/nan.obj") +
                                        ": nothing to render: every one of its 2 triangles has NaN, infinite or huge "
                                        "coordinates (dropped)");
  const Scene lines = load_scene(write_file("junk/lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"));
  EXPECT_NE(nothing_to_render(lines).find("it has only points and lines (1 primitive), no triangles"), std::string::npos)
      << nothing_to_render(lines);
  EXPECT_EQ(nothing_to_render(load_default_scene()), "");

  const std::string truncated_path = temp_path("junk/truncated.obj");
  auto r = test::run_vkrt("render " + truncated_path + " --size 8 --spp 1 -o " + temp_path("junk/t.png"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("vkrt render: error: " + truncated_path +
                          ": nothing to render: it has no faces ('f' lines) (--allow-empty renders it anyway)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(temp_path("junk/t.png")));
  r = test::run_vkrt("render " + truncated_path + " --allow-empty --size 8 --spp 1 -o " + temp_path("junk/t.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + truncated_path + ": nothing to render"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(temp_path("junk/t.png")));
  r = test::run_vkrt("export-triangles " + truncated_path + " " + temp_path("junk/t.tris"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("nothing to render"), std::string::npos) << r.output;
  // A folder, and a file without an extension.
  r = test::run_vkrt("render " + temp_path("junk") + " -o " + temp_path("junk/f.png"));
  EXPECT_NE(r.output.find(temp_path("junk") + ": is a folder, not a scene file (vkrt reads"), std::string::npos) << r.output;
  r = test::run_vkrt("render " + write_file("junk/noext", "v 0 0 0\n") + " -o " + temp_path("junk/f.png"));
  EXPECT_NE(r.output.find("noext: has no file extension to tell its format"), std::string::npos) << r.output;
}

}  // namespace vkrt
