// KHR_lights_punctual: light definitions in the root extension, instanced
// by nodes (extensions.KHR_lights_punctual.light), in world space. Read
// from tinygltf's extension values rather than Model::lights, which cannot
// tell an absent range from range 0.
#include <glm/gtc/constants.hpp>

#include "scene/gltf_values.hpp"

namespace vkrt::gltf {
namespace {

constexpr const char* kExtension = "KHR_lights_punctual";

Light read_light(const Source& src, int index, const tinygltf::Value& v) {
  Light l;
  if (const auto* name = member(v, "name"); name != nullptr && name->IsString()) l.name = name->Get<std::string>();
  const std::string what = "light " + std::to_string(index) + name_suffix(l.name);
  if (!v.IsObject()) src.fail(what + " is not a JSON object");
  const auto* type = member(v, "type");
  if (type == nullptr || !type->IsString()) src.fail(what + " has no type (directional, point or spot)");
  const std::string t = type->Get<std::string>();
  if (t == "directional") l.type = Light::Type::Directional;
  else if (t == "point") l.type = Light::Type::Point;
  else if (t == "spot") l.type = Light::Type::Spot;
  else src.fail(what + " has type '" + t + "', expected directional, point or spot");
  if (const auto* c = member(v, "color")) {
    const auto rgb = numbers<3>(src, what, "color", *c);
    for (size_t i = 0; i < 3; ++i) check_range(src, what, "color[" + std::to_string(i) + "]", rgb[i], 0.0, 1.0);
    l.colour = glm::vec3(float(rgb[0]), float(rgb[1]), float(rgb[2]));
  }
  if (const auto* i = member(v, "intensity")) {
    const double intensity = number(src, what, "intensity", *i);
    check_at_least(src, what, "intensity", intensity, 0.0);
    l.intensity = float(intensity);
  }
  if (const auto* r = member(v, "range")) {
    const double range = number(src, what, "range", *r);
    if (!(range > 0.0) || std::isinf(range)) src.fail(what + " has range " + num(range) + ", expected a number > 0");
    if (l.type == Light::Type::Directional)
      src.fail(what + " is directional but has a range (allowed only on point and spot lights)");
    l.range = float(range);
  }
  if (l.type == Light::Type::Spot) {
    // tinygltf refuses a spot light without its spot object, and keeps an
    // empty one ({}, all defaults) as a null value.
    double inner = 0.0, outer = glm::quarter_pi<double>();
    if (const auto* spot = member(v, "spot")) {
      if (const auto* a = member(*spot, "innerConeAngle")) inner = number(src, what, "spot.innerConeAngle", *a);
      if (const auto* a = member(*spot, "outerConeAngle")) outer = number(src, what, "spot.outerConeAngle", *a);
    }
    if (!(inner >= 0.0 && inner < outer && outer <= glm::half_pi<double>()))
      src.fail(what + " has spot cone angles inner " + num(inner) + " and outer " + num(outer) +
               ", expected 0 <= inner < outer <= pi/2");
    l.inner_cone = float(inner);
    l.outer_cone = float(outer);
  }
  return l;
}

bool usable(const glm::dvec3& v) {
  const double len = glm::length(v);
  return len > 0.0 && std::isfinite(len);
}

}  // namespace

std::vector<Light> load_lights(const Source& src) {
  std::vector<Light> lights;
  const tinygltf::Value* root = extension(src.model.extensions, kExtension);
  if (root == nullptr) return lights;
  const auto* list = member(*root, "lights");
  if (list == nullptr) return lights;
  if (!list->IsArray()) src.fail(std::string("the root ") + kExtension + " has lights that are not an array");
  for (size_t i = 0; i < list->ArrayLen(); ++i) lights.push_back(read_light(src, int(i), list->Get(int(i))));
  return lights;
}

// Position from the node's world transform; direction its -Z, normalised;
// intensity, range and cones are unaffected by the node's scale.
void instance_light(const Source& src, int node, const glm::dmat4& world, const std::vector<Light>& lights,
                    Scene& scene) {
  const tinygltf::Value* x = extension(src.model.nodes[size_t(node)].extensions, kExtension);
  if (x == nullptr) return;
  const std::string what = "node " + std::to_string(node) + name_suffix(src.model.nodes[size_t(node)].name);
  const auto* ref = member(*x, "light");
  if (ref == nullptr) src.fail(what + " has a " + kExtension + " extension without a light index");
  const int index = integer(src, what, "KHR_lights_punctual light index", *ref);
  if (index < 0 || size_t(index) >= lights.size())
    src.fail(what + " refers to missing light " + std::to_string(index) + ": the file has " +
             std::to_string(lights.size()) + " lights");
  Light l = lights[size_t(index)];
  const glm::dvec3 position(world[3]);
  const glm::dvec3 direction = glm::dmat3(world) * glm::dvec3(0.0, 0.0, -1.0);
  // A point light has no direction, a directional light no position.
  const bool positioned = l.type != Light::Type::Directional, directed = l.type != Light::Type::Point;
  if ((directed && !usable(direction)) || (positioned && !std::isfinite(glm::length(position))))
    src.fail(what + " (light " + std::to_string(index) + name_suffix(l.name) +
             ") has a degenerate or non-finite transform");
  l.position = glm::vec3(position);
  if (usable(direction)) l.direction = glm::vec3(glm::normalize(direction));
  scene.lights.push_back(std::move(l));
}

}  // namespace vkrt::gltf
