// One entry point for every kind of scene a command accepts.
#pragma once
#include <string>

#include "scene/gltf_loader.hpp"
#include "scene/scene.hpp"

namespace vkrt {

// A .gltf/.glb path, a procedural: spec (scene/procedural.hpp), or, for an
// empty string, the built-in default scene.
Scene load_scene(const std::string& spec, const GltfLoadOptions& options = {});

}  // namespace vkrt
