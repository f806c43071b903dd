// glTF 2.0 loading (.gltf and .glb) into the scene model.
#pragma once
#include <string>

#include "scene/scene.hpp"

namespace vkrt {

// Loads the default scene (or scene 0) of a glTF file. Throws vkrt::Error
// with the file name and the problem on malformed input.
Scene load_gltf(const std::string& path);

}  // namespace vkrt

namespace vkrt {

// Loads a .gltf given as JSON text (buffers as data: URIs); `name` is used
// in messages and as Scene::source.
Scene load_gltf_text(const std::string& text, const std::string& name);

}  // namespace vkrt
