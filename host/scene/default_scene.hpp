// The built-in default scene: scenes/cornell_box.gltf, embedded in the binary
// at build time so that `vkrt render` works from any directory.
#pragma once
#include "scene/scene.hpp"

namespace vkrt {

Scene load_default_scene();

}  // namespace vkrt
