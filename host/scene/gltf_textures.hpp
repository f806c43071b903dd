// The textures materials use (glTF 2.0 §3.8 "Texture Data": textures,
// images, samplers), each decoded once, on first use, to RGBA8. Not a
// public header: the loader's (gltf_material.cpp).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "scene/gltf_internal.hpp"

namespace vkrt::gltf {

class TextureTable {
 public:
  TextureTable(const Source& src, Scene& scene) : src_(src), scene_(scene) {}

  // A provisional id for glTF texture `index`, used by `user` ("material 2
  // 'visor' normal texture"), for a TextureRef until finish(); -1 when the
  // texture has no image vkrt reads. A missing texture, image or sampler
  // index, or a bad sampler value, is an error here.
  int32_t get(int index, const std::string& user);

  // Decodes every texture asked for, once each and in parallel, appends
  // those that decoded to scene.textures (in first-use order) and rewrites
  // the materials' TextureRefs from provisional ids to scene indices. An
  // image that is missing or cannot be decoded gives -1 (the material keeps
  // its factor) and one warning naming the texture and its users, or an
  // error with options.strict. A texture whose only image is in an
  // extension vkrt does not read (KHR_texture_basisu, EXT_texture_webp, ...)
  // is one ignored-feature line per extension.
  void finish();

 private:
  struct Pending {
    int texture;  // glTF texture index
    std::string name;
    const uint8_t* bytes;  // encoded image
    size_t size;
    std::string missing;   // why there are no bytes (when size is 0)
    Texture sampled;       // wraps and filters; the pixels once decoded
    std::string problem;   // why it did not decode; empty: decoded
    std::vector<std::string> users;
  };
  struct Failure {
    std::string what, reason;
    std::vector<std::string> users;
  };
  int32_t add(int index, const std::string& user);
  void decode_all();

  const Source& src_;
  Scene& scene_;
  std::map<int, int32_t> remap_;               // glTF texture -> provisional id or -1
  std::vector<Pending> pending_;               // by provisional id
  std::vector<Failure> failures_;              // textures that did not decode, or have no image
  std::map<int, size_t> no_source_;            // glTF texture -> its entry in failures_
  std::map<std::string, int> extension_only_;  // extension -> textures with only its image
};

}  // namespace vkrt::gltf
