#include "shading_scenes.hpp"

#include <cmath>

#include "check.hpp"

namespace vkrt::test {

SceneBuilder::SceneBuilder(std::string name) { scene_.source = std::move(name); }

uint32_t SceneBuilder::material(const Material& m) {
  scene_.materials.push_back(m);
  return uint32_t(scene_.materials.size() - 1);
}

uint32_t SceneBuilder::texture(const Texture& t) {
  scene_.textures.push_back(t);
  return uint32_t(scene_.textures.size() - 1);
}

void SceneBuilder::look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float yfov) {
  Camera c;
  c.position = eye;
  c.forward = glm::normalize(target - eye);
  c.up = glm::normalize(up - glm::dot(up, c.forward) * c.forward);
  c.yfov = yfov;
  scene_.cameras = {{c, "test"}};
}

void SceneBuilder::triangle(const std::array<glm::vec3, 3>& p, uint32_t material, const std::array<Corner, 3>& c) {
  CHECK(material < scene_.materials.size());
  for (int i = 0; i < 3; ++i) {
    scene_.positions.push_back(p[i]);
    corners_.push_back(c[i]);
  }
  scene_.material_ids.push_back(material);
}

void SceneBuilder::quad(const std::array<glm::vec3, 4>& p, uint32_t material, std::array<Corner, 4> c) {
  bool uv_given = false;
  for (const Corner& k : c) uv_given |= k.uv != glm::vec2(0.0f);
  if (!uv_given) {
    c[0].uv = {0, 0};
    c[1].uv = {1, 0};
    c[2].uv = {1, 1};
    c[3].uv = {0, 1};
  }
  triangle({p[0], p[1], p[2]}, material, {c[0], c[1], c[2]});
  triangle({p[0], p[2], p[3]}, material, {c[0], c[2], c[3]});
}

void SceneBuilder::sphere(glm::vec3 centre, float radius, uint32_t stacks, uint32_t slices, uint32_t material) {
  auto at = [&](uint32_t i, uint32_t j) {
    double theta = M_PI * double(i) / stacks, phi = 2.0 * M_PI * double(j % slices) / slices;
    return glm::vec3(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                     float(std::sin(theta) * std::sin(phi)));
  };
  auto corner = [&](glm::vec3 n) { return Corner{n, glm::vec2(0.0f), glm::vec4(0.0f)}; };
  for (uint32_t i = 0; i < stacks; ++i)
    for (uint32_t j = 0; j < slices; ++j) {
      glm::vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      // Outwards: (a, d, c) and (a, c, b) for phi increasing towards +z.
      if (i + 1 < stacks) triangle({centre + radius * a, centre + radius * c, centre + radius * b}, material,
                                   {corner(a), corner(c), corner(b)});
      if (i > 0) triangle({centre + radius * a, centre + radius * d, centre + radius * c}, material,
                          {corner(a), corner(d), corner(c)});
    }
}

Scene SceneBuilder::finish() const {
  Scene s = scene_;
  bool normals = false, uvs = false, tangents = false;
  for (const Corner& c : corners_) {
    normals |= c.normal != glm::vec3(0.0f);
    tangents |= c.tangent != glm::vec4(0.0f);
  }
  for (const Material& m : s.materials)
    uvs |= m.base_color_texture.used() || m.metallic_roughness_texture.used() || m.normal_texture.used() ||
           m.occlusion_texture.used() || m.emissive_texture.used();
  for (const Corner& c : corners_) {
    if (normals) s.normals.push_back(c.normal);
    if (uvs) s.texcoords.push_back(c.uv);
    if (tangents) s.tangents.push_back(c.tangent);
  }
  if (s.materials.empty()) s.materials.push_back(Material{});
  s.mesh_instances = 1;
  return s;
}

Material make_material(glm::vec3 base, float metallic, float roughness) {
  Material m;
  m.base_color = glm::vec4(base, 1.0f);
  m.metallic = metallic;
  m.roughness = roughness;
  return m;
}

Texture make_texture(uint32_t width, uint32_t height, std::vector<uint8_t> rgba8, bool nearest) {
  CHECK(rgba8.size() == size_t(width) * height * 4);
  Texture t;
  t.width = width;
  t.height = height;
  t.rgba8 = std::move(rgba8);
  if (nearest) t.mag_filter = t.min_filter = 9728;
  t.name = "test texture";
  return t;
}

}  // namespace vkrt::test
