#include "scene/default_scene.hpp"

#include <string>

#include "default_scene_data.h"
#include "scene/gltf_loader.hpp"

namespace vkrt {

Scene load_default_scene() {
  std::string text(reinterpret_cast<const char*>(default_scene_gltf), sizeof(default_scene_gltf));
  return load_gltf_text(text, "built-in scenes/cornell_box.gltf");
}

}  // namespace vkrt
