// libFuzzer target: the glTF loader on any bytes, as load_gltf_text takes
// them: .gltf JSON, or a .glb recognised by its magic (glTF 2.0 §4.4). The
// scene has no folder, so external URIs are refused and nothing outside the
// input is read; buffers and images come from data: URIs or the GLB's BIN
// chunk, and the textures a drawn material uses are decoded. A scene that
// loads is checked and made into shading data (scene_invariants.hpp). The
// same bytes are loaded again posed at a time taken from their length
// (scene/gltf_animation.hpp: the animation's samplers and channels) and
// with its instances kept (Scene::instances) and its deformation
// (Scene::deformation), which must refuse or load as cleanly; the
// deformation's double pose at that time must be the loaded triangles,
// corner by corner (scene/deformation.hpp).
#include <cstdint>
#include <string>

#include "check.hpp"
#include "scene/deformation.hpp"
#include "scene/gltf_loader.hpp"
#include "scene_invariants.hpp"

namespace {

void check_deformation(const vkrt::Scene& scene, double time) {
  const vkrt::Deformation& d = *scene.deformation;
  CHECK(d.corners.size() == scene.positions.size());
  for (uint32_t c : d.corners) CHECK(c < d.vertices.size());
  const std::vector<glm::dvec3> posed = vkrt::pose_corners(d, d.pose_at(time));
  for (size_t i = 0; i < posed.size(); ++i) CHECK(glm::vec3(posed[i]) == scene.positions[i]);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  vkrt::fuzz::load_and_check([&] { return vkrt::load_gltf_text(bytes, "fuzz.gltf"); });
  // Posed, and with its instances kept (two levels; Auto or TwoLevel by the length).
  vkrt::GltfLoadOptions posed;
  posed.time = double(size % 97) / 16.0 - 1.0;  // before, inside and after typical key ranges
  posed.instances = size % 2 ? vkrt::InstancesMode::Auto : vkrt::InstancesMode::TwoLevel;
  posed.deformation = true;
  vkrt::fuzz::load_and_check([&] {
    vkrt::Scene scene = vkrt::load_gltf_text(bytes, "fuzz.gltf", posed);
    if (scene.deformation) check_deformation(scene, *posed.time);
    return scene;
  });
  return 0;
}
