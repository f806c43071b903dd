// Textures, images and samplers (glTF 2.0 §3.8).
#include "scene/gltf_textures.hpp"

#include <climits>

#include <stb_image.h>

#include "scene/gltf_accessor.hpp"

namespace vkrt::gltf {
namespace {

// Decoding an image either gives a texture or says why not.
struct Decoded {
  Texture texture;
  std::string problem;  // empty: decoded
};

// The encoded bytes of an image: its buffer view, or the URI's contents that
// gltf_loader.cpp's image callback kept (empty when the file was missing).
ByteRange encoded_image(const Source& src, int index, const std::string& what) {
  const auto& image = src.model.images[size_t(index)];
  if (image.bufferView >= 0) return buffer_view_bytes(src, image.bufferView, what);
  return {image.image.data(), image.image.size()};
}

// Decodes to RGBA8: stb_image expands 1 to 3 channels to RGBA (grey to RGB,
// opaque alpha) and converts 16-bit channels to 8-bit.
Decoded decode(const Source& src, int index, const std::string& what) {
  const auto& image = src.model.images[size_t(index)];
  const ByteRange bytes = encoded_image(src, index, what);
  if (bytes.size == 0) {
    const bool file = !image.uri.empty() && image.uri.rfind("data:", 0) != 0;
    return {{}, file ? "could not be read from '" + image.uri + "'" : "has no data"};
  }
  if (bytes.size > size_t(INT_MAX)) return {{}, "is larger than 2 GiB"};
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(bytes.data, int(bytes.size), &w, &h, &channels, 4);
  if (pixels == nullptr)
    return {{}, std::string("cannot be decoded (PNG and JPEG are supported): ") + stbi_failure_reason()};
  Decoded d;
  d.texture.width = uint32_t(w);
  d.texture.height = uint32_t(h);
  d.texture.rgba8.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
  stbi_image_free(pixels);
  return d;
}

void check_value(const Source& src, const std::string& what, const char* field, int value,
                 std::initializer_list<int> allowed, const char* expected) {
  for (int a : allowed)
    if (value == a) return;
  src.fail(what + " has " + field + " " + std::to_string(value) + ", expected " + expected);
}

// §3.8.3 "Samplers": wrap modes (REPEAT without a sampler) and filters
// (-1: unset, the renderer chooses).
void apply_sampler(const Source& src, int sampler, const std::string& user, Texture& t) {
  if (sampler < 0) return;
  const auto& samplers = src.model.samplers;
  if (size_t(sampler) >= samplers.size())
    src.fail(user + " refers to missing sampler " + std::to_string(sampler) + ": the file has " +
             std::to_string(samplers.size()) + " samplers");
  const auto& s = samplers[size_t(sampler)];
  const std::string what = "sampler " + std::to_string(sampler) + quoted(s.name);
  const char* wraps = "33071 (CLAMP_TO_EDGE), 33648 (MIRRORED_REPEAT) or 10497 (REPEAT)";
  check_value(src, what, "wrapS", s.wrapS, {33071, 33648, 10497}, wraps);
  check_value(src, what, "wrapT", s.wrapT, {33071, 33648, 10497}, wraps);
  check_value(src, what, "magFilter", s.magFilter, {-1, 9728, 9729}, "9728 (NEAREST) or 9729 (LINEAR)");
  check_value(src, what, "minFilter", s.minFilter, {-1, 9728, 9729, 9984, 9985, 9986, 9987},
              "9728, 9729 or 9984 to 9987 (the mipmap modes)");
  t.wrap_s = s.wrapS;
  t.wrap_t = s.wrapT;
  t.mag_filter = s.magFilter;
  t.min_filter = s.minFilter;
}

}  // namespace

int32_t TextureTable::get(int index, const std::string& user) {
  const auto& textures = src_.model.textures;
  if (index < 0 || size_t(index) >= textures.size())
    src_.fail(user + " refers to missing texture " + std::to_string(index) + ": the file has " +
              std::to_string(textures.size()) + " textures");
  if (const auto it = remap_.find(index); it != remap_.end()) {
    if (const auto f = failures_.find(index); f != failures_.end()) f->second.users.push_back(user);
    return it->second;
  }
  return remap_[index] = add(index, user);
}

int32_t TextureTable::add(int index, const std::string& user) {
  const auto& tex = src_.model.textures[size_t(index)];
  const std::string what = "texture " + std::to_string(index) + quoted(tex.name);
  if (tex.source < 0) {
    // The image comes only from an extension (KHR_texture_basisu,
    // EXT_texture_webp, ...) that vkrt does not decode; with a fallback
    // `source` that one is used instead.
    for (const auto& [name, value] : tex.extensions)
      if (value.IsObject() && value.Has("source")) {
        ++extension_only_[name];
        return -1;
      }
    failures_[index] = {what, "has no image source", {user}};
    if (src_.options.strict) src_.fail(what + " has no image source (used by " + user + ")");
    return -1;
  }
  const auto& images = src_.model.images;
  if (size_t(tex.source) >= images.size())
    src_.fail(what + " refers to missing image " + std::to_string(tex.source) + ": the file has " +
              std::to_string(images.size()) + " images");
  const std::string name =
      "image " + std::to_string(tex.source) + quoted(images[size_t(tex.source)].name) + " (" + what + ")";
  Decoded d = decode(src_, tex.source, name);
  if (!d.problem.empty()) {
    if (src_.options.strict) src_.fail(name + " " + d.problem + " (used by " + user + ")");
    failures_[index] = {name, d.problem, {user}};
    return -1;
  }
  d.texture.name = name;
  apply_sampler(src_, tex.sampler, what, d.texture);
  scene_.textures.push_back(std::move(d.texture));
  return int32_t(scene_.textures.size() - 1);
}

void TextureTable::finish() {
  for (const auto& [index, f] : failures_) {
    std::string users;
    for (size_t i = 0; i < f.users.size(); ++i) users += (i == 0 ? "" : ", ") + f.users[i];
    scene_.warnings.push_back(f.what + " " + f.reason + ": not used by " + users +
                              (f.users.size() == 1 ? ", which keeps its factor" : ", which keep their factors"));
  }
  for (const auto& [extension, count] : extension_only_)
    scene_.ignored_features.push_back(std::to_string(count) +
                                      (count == 1 ? " texture has its image" : " textures have their image") +
                                      " only in " + extension +
                                      ", which vkrt does not decode (no fallback source): not used");
}

}  // namespace vkrt::gltf
