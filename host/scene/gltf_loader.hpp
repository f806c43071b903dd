// glTF 2.0 loading (.gltf and .glb) into the scene model.
#pragma once
#include <optional>
#include <string>

#include "scene/instances.hpp"
#include "scene/scene.hpp"

namespace vkrt {

struct GltfLoadOptions {
  // External URIs may name any file (by default they must stay inside the
  // scene file's folder: scene/gltf_uris.hpp).
  bool allow_external_paths = false;
  // A texture whose image is missing or cannot be decoded is an error (by
  // default a warning in Scene::warnings, and the material keeps its factor).
  bool strict = false;
  // The pose of an animation at this time, seconds (scene/gltf_animation.hpp):
  // its channels' node transforms and morph weights; none: the nodes as
  // the file gives them. `animation`: "" the first, an index or a name.
  std::optional<double> time;
  std::string animation;
  // Also keep the meshes in their own space and their instances
  // (Scene::instances): Auto when some mesh is drawn more than once or,
  // with `deformation`, the file's animation moves its instances rigidly
  // (no skin, no morph target: played by the top level), TwoLevel always
  // (load_scene: for every kind of scene). Flatten: not.
  InstancesMode instances = InstancesMode::Flatten;
  // Also keep what posing the scene at other times needs
  // (Scene::deformation, scene/deformation.hpp), when the file has an
  // animation (`animation` chooses which pose_at plays).
  bool deformation = false;
};

// Loads the default scene (or scene 0) of a glTF file. Throws vkrt::Error
// with the file name and the problem on malformed input, on a URI that
// leaves the file's folder, and on a required extension vkrt lacks.
// Implemented beside glTF 2.0 core (sparse accessors included):
// KHR_mesh_quantization, KHR_texture_transform, KHR_materials_emissive_strength
// and KHR_lights_punctual; what the file has that vkrt does not apply is
// listed in Scene::ignored_features.
Scene load_gltf(const std::string& path, const GltfLoadOptions& options = {});

}  // namespace vkrt

namespace vkrt {

// Loads a .gltf given as JSON text (buffers as data: URIs; it has no folder,
// so paths are refused unless options allow them, then relative to the
// working directory); `name` is used in messages and as Scene::source.
Scene load_gltf_text(const std::string& text, const std::string& name, const GltfLoadOptions& options = {});

}  // namespace vkrt
