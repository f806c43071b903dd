// glTF loader test helpers: Doc (gltf_doc.hpp) builds a .gltf in memory
// (one buffer, base64), LoaderTest writes it into the test's own folder and loads it or
// checks the one vkrt::Error it gives. Shared by tests/test_loader*.cpp.
#pragma once
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "check.hpp"
#include "gltf_doc.hpp"
#include "scene/gltf_loader.hpp"

namespace loader_test {

namespace fs = std::filesystem;

// Each test writes its files into its own temporary folder.
class LoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("vkrt_") + info->test_suite_name() + "_" +
                                        info->name() + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& content) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  vkrt::Scene load(const Doc& d, const std::string& name = "scene.gltf", const vkrt::GltfLoadOptions& o = {}) {
    return vkrt::load_gltf(write(name, d.text()), o);
  }
  // Loading `path` throws one vkrt::Error that starts with the path and
  // contains `word`.
  static void expect_error(const std::string& path, const std::string& word, const vkrt::GltfLoadOptions& o = {}) {
    try {
      vkrt::load_gltf(path, o);
      ADD_FAILURE() << "no error loading " << path << " (expected '" << word << "')";
    } catch (const vkrt::Error& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << m;
      EXPECT_NE(m.find(word), std::string::npos) << "'" << word << "' not in: " << m;
    }
  }
  void expect_error(const Doc& d, const std::string& word, const vkrt::GltfLoadOptions& o = {}) {
    expect_error(write("bad.gltf", d.text()), word, o);
  }

  fs::path dir_;
};

// `text` contains `word` (for warnings and ignored features).
inline bool has(const std::vector<std::string>& lines, const std::string& word) {
  for (const std::string& l : lines)
    if (l.find(word) != std::string::npos) return true;
  return false;
}

inline float distance(const vec4& a, const vec4& b) { return glm::length(a - b); }

// A triangle on node 0 and one animation over it; `channels` are added by
// the tests with sampler(...) and channel(...).
struct AnimatedDoc {
  Doc d;
  json anim = {{"name", "move"}, {"samplers", json::array()}, {"channels", json::array()}};

  AnimatedDoc() { d.triangle_mesh(d.positions(kTri)); }
  int times(const std::vector<float>& t) { return d.accessor(d.view(t), kFloat, t.size(), "SCALAR"); }
  int sampler(const std::vector<float>& t, int output, const char* interpolation = "LINEAR") {
    anim["samplers"].push_back({{"input", times(t)}, {"output", output}, {"interpolation", interpolation}});
    return int(anim["samplers"].size()) - 1;
  }
  void channel(int sampler, const char* path, int node = 0) {
    anim["channels"].push_back({{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}});
  }
  int vec3s(const std::vector<vec3>& v) { return d.positions(v); }
  int scalars(const std::vector<float>& v) { return d.accessor(d.view(v), kFloat, v.size(), "SCALAR"); }
  std::string text() {
    d.j["animations"] = json::array({anim});
    return d.text();
  }
};

}  // namespace loader_test
