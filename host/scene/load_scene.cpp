#include "scene/load_scene.hpp"

#include "scene/default_scene.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/procedural.hpp"

namespace vkrt {

Scene load_scene(const std::string& spec, const GltfLoadOptions& options) {
  if (spec.empty()) return load_default_scene();
  if (is_procedural_spec(spec)) return make_procedural_scene(spec);
  return load_gltf(spec, options);
}

}  // namespace vkrt
