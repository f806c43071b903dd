// The textures materials use (glTF 2.0 §3.8 "Texture Data": textures,
// images, samplers), each decoded once, on first use, to RGBA8. Not a
// public header: the loader's (gltf_material.cpp).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "scene/gltf_internal.hpp"

namespace vkrt::gltf {

class TextureTable {
 public:
  TextureTable(const Source& src, Scene& scene) : src_(src), scene_(scene) {}

  // The scene texture of glTF texture `index`, used by `user` ("material 2
  // 'visor' normal texture"). A missing texture index or sampler, or a bad
  // sampler value, is an error; an image that is missing or cannot be
  // decoded gives -1 (the material keeps its factor) and one warning per
  // texture naming its users, or an error with options.strict. A texture
  // whose only image is in an extension vkrt does not read (KHR_texture_basisu,
  // EXT_texture_webp, ...) also gives -1, counted in ignored_features.
  int32_t get(int index, const std::string& user);

  // Adds the warnings and ignored-feature lines, each once.
  void finish();

 private:
  struct Failure {
    std::string what, reason;
    std::vector<std::string> users;
  };
  int32_t add(int index, const std::string& user);

  const Source& src_;
  Scene& scene_;
  std::map<int, int32_t> remap_;               // glTF texture -> scene texture or -1
  std::map<int, Failure> failures_;            // by glTF texture
  std::map<std::string, int> extension_only_;  // extension -> textures with only its image
};

}  // namespace vkrt::gltf
