// A binary glTF (glTF 2.0 §4.4) of one triangle whose material's base
// colour texture is `image` (encoded bytes, e.g. a PNG), stored as a buffer
// view of the BIN chunk: the texture fuzz target wraps its input in it, so
// that the bytes reach the decoder through the loader's own path
// (scene/gltf_textures.cpp), and the seed writer gives the glTF target one.
#pragma once
#include <string>

namespace vkrt::fuzz {

std::string textured_glb(const std::string& image);

}  // namespace vkrt::fuzz
