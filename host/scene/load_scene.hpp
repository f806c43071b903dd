// One entry point for every kind of scene a command accepts.
#pragma once
#include <string>

#include "scene/gltf_loader.hpp"
#include "scene/scene.hpp"

namespace vkrt {

// A .gltf/.glb, .obj or .ply path (by its extension, in any case;
// mesh_files.hpp), a procedural: spec (scene/procedural.hpp), or, for an
// empty string, the built-in default scene. Another extension is an error
// naming the formats vkrt reads.
Scene load_scene(const std::string& spec, const GltfLoadOptions& options = {});

}  // namespace vkrt
