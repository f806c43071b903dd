// Textures, images and samplers (glTF 2.0 §3.8).
#include "scene/gltf_textures.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "image/rgba8_decode.hpp"

#include "scene/gltf_accessor.hpp"
#include "scene/gltf_uris.hpp"

namespace vkrt::gltf {
namespace {

const std::string kDecoderFailure = "cannot be decoded (PNG and JPEG are supported): ";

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
  const std::string what = "sampler " + std::to_string(sampler) + name_suffix(s.name);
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
    if (it->second >= 0) pending_[size_t(it->second)].users.push_back(user);
    if (const auto f = no_source_.find(index); f != no_source_.end()) failures_[f->second].users.push_back(user);
    return it->second;
  }
  return remap_[index] = add(index, user);
}

namespace {

// Why the image file `uri` beside the glTF `gltf_path` gave no bytes: it is
// not there, not a file, empty, or cannot be opened (the system's reason).
std::string unreadable_reason(const std::string& gltf_path, const std::string& uri) {
  namespace fs = std::filesystem;
  const fs::path file = fs::path(gltf_path).parent_path() / percent_decoded(uri);
  std::error_code ec;
  if (!fs::exists(file, ec)) return "no such file: " + file.string();
  if (!fs::is_regular_file(file, ec)) return "not a regular file: " + file.string();
  if (fs::file_size(file, ec) == 0) return "the file is empty: " + file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::string(std::strerror(errno)) + ": " + file.string();
  return "it could not be read: " + file.string();
}

}  // namespace

int32_t TextureTable::add(int index, const std::string& user) {
  const auto& tex = src_.model.textures[size_t(index)];
  const std::string what = "texture " + std::to_string(index) + name_suffix(tex.name);
  if (tex.source < 0) {
    // The image comes only from an extension (KHR_texture_basisu,
    // EXT_texture_webp, ...) that vkrt does not decode; with a fallback
    // `source` that one is used instead.
    for (const auto& [name, value] : tex.extensions)
      if (value.IsObject() && value.Has("source")) {
        ++extension_only_[name];
        return -1;
      }
    if (src_.options.strict) src_.fail(what + " has no image source (used by " + user + ")");
    no_source_[index] = failures_.size();
    failures_.push_back({what, "has no image source", {user}});
    return -1;
  }
  const auto& images = src_.model.images;
  if (size_t(tex.source) >= images.size())
    src_.fail(what + " refers to missing image " + std::to_string(tex.source) + ": the file has " +
              std::to_string(images.size()) + " images");
  const auto& image = images[size_t(tex.source)];
  Pending p{index, "image " + std::to_string(tex.source) + name_suffix(image.name) + " (" + what + ")", nullptr, 0,
            "", {}, "", {user}};
  // The encoded bytes: the image's buffer view, or the URI's contents that
  // gltf_loader.cpp's image callback kept (none when the file was missing).
  const ByteRange bytes = image.bufferView >= 0 ? buffer_view_bytes(src_, image.bufferView, p.name)
                                                : ByteRange{image.image.data(), image.image.size()};
  p.bytes = bytes.data;
  p.size = bytes.size;
  if (p.size == 0)
    p.missing = !image.uri.empty() && image.uri.rfind("data:", 0) != 0
                    ? "could not be read from '" + image.uri + "' (" + unreadable_reason(src_.path, image.uri) + ")"
                    : "has no data";
  p.sampled.name = p.name;
  apply_sampler(src_, tex.sampler, what, p.sampled);
  pending_.push_back(std::move(p));
  return int32_t(pending_.size() - 1);
}

// One thread per core (at most one per image), each taking the next image.
void TextureTable::decode_all() {
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < pending_.size();) {
      Pending& p = pending_[i];
      try {
        p.problem = p.size == 0 ? p.missing : decode_rgba8(p.bytes, p.size, kDecoderFailure, p.sampled.width, p.sampled.height, p.sampled.rgba8);
      } catch (const std::bad_alloc&) {
        p.problem = "cannot be decoded: out of memory";
      }
    }
  };
  const size_t threads = std::min<size_t>(pending_.size(), std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

void TextureTable::finish() {
  decode_all();
  std::vector<int32_t> scene_index(pending_.size(), -1);
  for (size_t i = 0; i < pending_.size(); ++i) {
    Pending& p = pending_[i];
    if (!p.problem.empty()) {
      if (src_.options.strict) src_.fail(p.name + " " + p.problem + " (used by " + p.users.front() + ")");
      failures_.push_back({p.name, p.problem, p.users});
      continue;
    }
    scene_index[i] = int32_t(scene_.textures.size());
    scene_.textures.push_back(std::move(p.sampled));
  }
  for (Material& m : scene_.materials)
    for (TextureRef* r : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                          &m.occlusion_texture, &m.emissive_texture})
      if (r->texture >= 0) r->texture = scene_index[size_t(r->texture)];
  for (const Failure& f : failures_) {
    std::string users;
    for (size_t i = 0; i < f.users.size(); ++i) users += (i == 0 ? "" : ", ") + f.users[i];
    scene_.warnings.push_back(f.what + " " + f.reason + ": " + users +
                              (f.users.size() == 1 ? " goes without it and keeps its factor"
                                                   : " go without it and keep their factors"));
  }
  for (const auto& [extension, count] : extension_only_)
    scene_.ignored_features.push_back(std::to_string(count) +
                                      (count == 1 ? " texture has its image" : " textures have their image") +
                                      " only in " + extension +
                                      ", which vkrt does not decode (no fallback source): not used");
}

}  // namespace vkrt::gltf
