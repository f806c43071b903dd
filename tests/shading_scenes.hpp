// Scenes built in code for the shading tests: quads, tessellated spheres,
// materials, textures, lights and a camera, with exactly the attributes a
// test asks for (a scene without normals has none, as from a file).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "scene/scene.hpp"

namespace vkrt::test {

// One corner's optional attributes; a zero normal or tangent means "none".
struct Corner {
  glm::vec3 normal{0.0f};
  glm::vec2 uv{0.0f};
  glm::vec4 tangent{0.0f};
};

class SceneBuilder {
 public:
  explicit SceneBuilder(std::string name);

  uint32_t material(const Material& m);
  uint32_t texture(const Texture& t);
  void light(const Light& l) { scene_.lights.push_back(l); }
  void look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float yfov);

  // A triangle; its winding normal cross(b - a, c - a) is its front.
  void triangle(const std::array<glm::vec3, 3>& p, uint32_t material, const std::array<Corner, 3>& c = {});
  // A quad a, b, c, d (counter-clockwise seen from its front) as (a, b, c)
  // and (a, c, d); uv (0,0), (1,0), (1,1), (0,1) unless given.
  void quad(const std::array<glm::vec3, 4>& p, uint32_t material, std::array<Corner, 4> c = {});
  // A sphere of stacks x slices quads (triangles at the poles) with exact
  // unit normals at the corners, wound outwards.
  void sphere(glm::vec3 centre, float radius, uint32_t stacks, uint32_t slices, uint32_t material);

  // The scene, with normals, texture coordinates and tangents present when
  // some corner has them.
  Scene finish() const;

 private:
  Scene scene_;
  std::vector<Corner> corners_;
};

// A glTF metallic-roughness material: base colour, metallic, roughness.
Material make_material(glm::vec3 base, float metallic, float roughness);
// A width x height texture from RGBA8 texels, row-major from the top.
Texture make_texture(uint32_t width, uint32_t height, std::vector<uint8_t> rgba8, bool nearest);

}  // namespace vkrt::test
