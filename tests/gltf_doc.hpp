// A glTF document built in memory (one buffer, written as base64), free of
// gtest and Vulkan: the loader tests (test_loader_doc.hpp) and the hostile
// corpus (hostile_corpus.cpp) build their files with it.
#pragma once
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace loader_test {

using json = nlohmann::json;
using glm::vec2;
using glm::vec3;
using glm::vec4;

inline std::string base64(const std::string& in) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    const size_t n = std::min<size_t>(3, in.size() - i);  // n bytes give n + 1 digits
    uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? uint8_t(in[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? abc[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

// A 2x1 RGB PNG: a red pixel, then a green one.
inline const char* kPng2x1 =
    "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAIAAAB7QOjdAAAAD0lEQVR4nGP4z8DA8J8BAAf/"
    "Af8Bf4mnAAAAAElFTkSuQmCC";

// A 1x1 grey-alpha PNG with 16-bit channels: grey 0x80ff, alpha 0xffff.
inline const char* kPngGrey16 =
    "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABEAQAAADljNBBAAAADUlEQVR4nGNo+P//PwAH/"
    "wN+E3MBswAAAABJRU5ErkJggg==";

// Bytes that are no image format stb_image reads.
inline const char* kNotAnImage = "data:image/png;base64,bm90IGFuIGltYWdl";

// Component types (glTF 2.0 §3.6.2.2).
enum Component : int { kByte = 5120, kUByte = 5121, kShort = 5122, kUShort = 5123, kUInt = 5125, kFloat = 5126 };

// A glTF document under construction, with one buffer.
struct Doc {
  json j = {{"asset", {{"version", "2.0"}}}};
  std::string bin;

  int view(const void* data, size_t size, size_t stride = 0) {
    while (bin.size() % 4) bin += '\0';
    json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", size}};
    if (stride) v["byteStride"] = stride;
    bin.append(static_cast<const char*>(data), size);
    return push("bufferViews", v);
  }
  template <class T>
  int view(const std::vector<T>& v, size_t stride = 0) {
    return view(v.data(), v.size() * sizeof(T), stride);
  }
  int accessor(int view, int component, size_t count, const char* type, size_t offset = 0) {
    return push("accessors", {{"bufferView", view}, {"componentType", component},
                              {"count", count}, {"type", type}, {"byteOffset", offset}});
  }
  int positions(const std::vector<vec3>& p) { return accessor(view(p), kFloat, p.size(), "VEC3"); }
  int vec2s(const std::vector<vec2>& v) { return accessor(view(v), kFloat, v.size(), "VEC2"); }
  int vec4s(const std::vector<vec4>& v) { return accessor(view(v), kFloat, v.size(), "VEC4"); }
  // Integer components, `n` per element, `normalized` or not.
  template <class T>
  int ints(const std::vector<T>& v, int component, const char* type, size_t n, bool normalized) {
    const int a = accessor(view(v), component, v.size() / n, type);
    if (normalized) j["accessors"][a]["normalized"] = true;
    return a;
  }
  template <class T>
  int indices(const std::vector<T>& v) {
    const int component = sizeof(T) == 1 ? kUByte : sizeof(T) == 2 ? kUShort : kUInt;
    return accessor(view(v.data(), v.size() * sizeof(T)), component, v.size(), "SCALAR");
  }
  int push(const char* key, const json& value) {
    j[key].push_back(value);
    return int(j[key].size()) - 1;
  }
  // One mesh of one primitive on one root node; returns the primitive.
  json& triangle_mesh(int pos, int idx = -1, int mode = 4) {
    json prim = {{"attributes", {{"POSITION", pos}}}, {"mode", mode}};
    if (idx >= 0) prim["indices"] = idx;
    const int mesh = push("meshes", {{"primitives", {prim}}});
    j["scenes"] = {{{"nodes", {push("nodes", {{"mesh", mesh}})}}}};
    return j["meshes"][mesh]["primitives"][0];
  }
  // A texture of the 2x1 PNG (its own image), optionally with a sampler.
  int texture(const char* uri = kPng2x1, int sampler = -1) {
    json t = {{"source", push("images", {{"uri", uri}})}};
    if (sampler >= 0) t["sampler"] = sampler;
    return push("textures", t);
  }
  std::string text() const {
    json out = j;
    if (!bin.empty())
      out["buffers"] = {{{"byteLength", bin.size()},
                         {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
    return out.dump();
  }
};

inline const std::vector<vec3> kTri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};

}  // namespace loader_test
