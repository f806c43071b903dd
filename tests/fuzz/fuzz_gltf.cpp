// libFuzzer target: the glTF loader on any bytes, as load_gltf_text takes
// them: .gltf JSON, or a .glb recognised by its magic (glTF 2.0 §4.4). The
// scene has no folder, so external URIs are refused and nothing outside the
// input is read; buffers and images come from data: URIs or the GLB's BIN
// chunk, and the textures a drawn material uses are decoded. A scene that
// loads is checked and made into shading data (scene_invariants.hpp). The
// same bytes are loaded again posed at a time taken from their length
// (scene/gltf_animation.hpp: the animation's samplers and channels) and
// with its instances kept (Scene::instances), which must refuse or load as
// cleanly.
#include <cstdint>
#include <string>

#include "scene/gltf_loader.hpp"
#include "scene_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  vkrt::fuzz::load_and_check([&] { return vkrt::load_gltf_text(bytes, "fuzz.gltf"); });
  // Posed, and with its instances kept (two levels; Auto or TwoLevel by the length).
  vkrt::GltfLoadOptions posed;
  posed.time = double(size % 97) / 16.0 - 1.0;  // before, inside and after typical key ranges
  posed.instances = size % 2 ? vkrt::InstancesMode::Auto : vkrt::InstancesMode::TwoLevel;
  vkrt::fuzz::load_and_check([&] { return vkrt::load_gltf_text(bytes, "fuzz.gltf", posed); });
  return 0;
}
