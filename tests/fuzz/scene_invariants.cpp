#include "scene_invariants.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "scene/instances.hpp"

namespace vkrt::fuzz {
namespace {

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz: the loaded scene breaks an invariant: %s\n", what.c_str());
  std::abort();
}

void require(bool ok, const std::string& what) {
  if (!ok) broken(what);
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check_ref(const Scene& s, const TextureRef& r, const std::string& what) {
  require(r.texture >= -1 && (r.texture < 0 || size_t(r.texture) < s.textures.size()),
          what + " refers to texture " + std::to_string(r.texture) + " of " + std::to_string(s.textures.size()));
  require(r.texcoord <= 1, what + " reads texture coordinate set " + std::to_string(r.texcoord));
}

void check_materials(const Scene& s) {
  require(!s.materials.empty(), "no material (the loader adds a default one)");
  for (size_t i = 0; i < s.materials.size(); ++i) {
    const Material& m = s.materials[i];
    const std::string what = "material " + std::to_string(i);
    check_ref(s, m.base_color_texture, what + " base colour");
    check_ref(s, m.metallic_roughness_texture, what + " metallic-roughness");
    check_ref(s, m.normal_texture, what + " normal");
    check_ref(s, m.occlusion_texture, what + " occlusion");
    check_ref(s, m.emissive_texture, what + " emissive");
  }
  for (size_t i = 0; i < s.textures.size(); ++i) {
    const Texture& t = s.textures[i];
    require(t.width > 0 && t.height > 0 && t.rgba8.size() == size_t(t.width) * t.height * 4,
            "texture " + std::to_string(i) + " is " + std::to_string(t.width) + "x" + std::to_string(t.height) +
                " with " + std::to_string(t.rgba8.size()) + " bytes");
  }
}

void check_geometry(const Scene& s) {
  const size_t corners = s.positions.size();
  require(corners % 3 == 0 && corners == 3 * s.material_ids.size(), "positions and material ids disagree");
  require(s.normals.empty() || s.normals.size() == corners, "normals are not one per corner");
  require(s.tangents.empty() || s.tangents.size() == corners, "tangents are not one per corner");
  require(s.texcoords.empty() || s.texcoords.size() == corners, "texcoords are not one per corner");
  require(s.texcoords1.empty() || s.texcoords1.size() == corners, "texcoords1 are not one per corner");
  require(s.colors.empty() || s.colors.size() == corners, "colours are not one per corner");
  for (size_t i = 0; i < corners; ++i) {
    const glm::vec3& p = s.positions[i];
    // The loaders drop triangles with a coordinate beyond this (scene.hpp).
    require(finite(p) && std::fabs(p.x) < 1.8e18f && std::fabs(p.y) < 1.8e18f && std::fabs(p.z) < 1.8e18f,
            "position " + std::to_string(i) + " is not finite or is huge");
  }
  for (size_t t = 0; t < s.material_ids.size(); ++t)
    require(s.material_ids[t] < s.materials.size(), "triangle " + std::to_string(t) + " has material " +
                                                         std::to_string(s.material_ids[t]) + " of " +
                                                         std::to_string(s.materials.size()));
}

void check_lights_and_cameras(const Scene& s) {
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const Light& l = s.lights[i];
    require(finite(l.position) && finite(l.direction) && finite(l.colour) && std::isfinite(l.intensity),
            "light " + std::to_string(i) + " has a non-finite value");
  }
  for (size_t i = 0; i < s.cameras.size(); ++i) {
    const Camera& c = s.cameras[i].camera;
    require(finite(c.position) && finite(c.forward) && finite(c.up) && c.yfov > 0.0f && c.yfov < 3.1416f,
            "camera " + std::to_string(i) + " is not finite or its yfov is outside (0, pi)");
  }
}

// Scene::instances (two levels) flatten to as many triangles as the scene
// has, every instance traceable (instance_problem) with dense first ids,
// its world box finite, and each flattened vertex inside its instance's
// box; the meshes' attributes are the scene's kinds, 3 per mesh triangle.
void check_instances(const Scene& s) {
  if (!s.instances) return;
  const InstancedGeometry& g = *s.instances;
  require(g.triangle_count() == s.triangle_count(), "the instances flatten to " + std::to_string(g.triangle_count()) +
                                                        " triangles, the scene has " + std::to_string(s.triangle_count()));
  uint64_t next = 0;
  for (size_t i = 0; i < g.instances.size(); ++i) {
    const MeshInstance& in = g.instances[i];
    require(in.mesh < g.meshes.size() && in.first_prim == next, "instance " + std::to_string(i) + " is misnumbered");
    Bounds mesh_box;
    for (const glm::vec3& p : g.meshes[in.mesh]) mesh_box.grow(p);
    require(instance_problem(mesh_box, in.object_to_world).empty(), "instance " + std::to_string(i) + " is kept untraceable");
    const Bounds box = instance_world_box(mesh_box, in.object_to_world);
    const std::vector<glm::vec3>& mesh = g.meshes[in.mesh];
    for (const glm::vec3& p : mesh) {
      const glm::vec3 w = to_world(in.object_to_world, p);
      require(glm::all(glm::lessThanEqual(box.lo, w)) && glm::all(glm::lessThanEqual(w, box.hi)),
              "a vertex of instance " + std::to_string(i) + " lies outside its world box");
    }
    next += mesh.size() / 3;
  }
  // The meshes' attributes (what the two-level renderer shades with): one
  // material per mesh triangle, each a material of the scene, and 3 per
  // triangle of every attribute present, as the scene has them.
  size_t triangles = 0;
  for (const auto& mesh : g.meshes) triangles += mesh.size() / 3;
  const MeshAttributes& a = g.attributes;
  require(a.material_ids.size() == triangles, "the meshes' material ids are not one per mesh triangle");
  for (uint32_t m : a.material_ids) require(m < s.materials.size(), "a mesh triangle's material is out of range");
  auto corners = [&](size_t n, bool scene_has, const char* what) {
    require(n == (scene_has ? 3 * triangles : 0), std::string("the meshes' ") + what + " do not match the scene's");
  };
  corners(a.normals.size(), !s.normals.empty(), "normals");
  corners(a.tangents.size(), !s.tangents.empty(), "tangents");
  corners(a.texcoords.size(), !s.texcoords.empty(), "texture coordinates");
  corners(a.texcoords1.size(), !s.texcoords1.empty(), "second texture coordinates");
  corners(a.colors.size(), !s.colors.empty(), "colours");
}

}  // namespace

void check_scene_invariants(const Scene& scene) {
  check_geometry(scene);
  check_instances(scene);
  check_materials(scene);
  check_lights_and_cameras(scene);
}

}  // namespace vkrt::fuzz
