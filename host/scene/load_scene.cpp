#include "scene/load_scene.hpp"

#include <filesystem>

#include "check.hpp"
#include "io/output_path.hpp"
#include "scene/default_scene.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/instances.hpp"
#include "scene/mesh_files.hpp"
#include "scene/procedural.hpp"

namespace vkrt {

namespace {

Scene load_any(const std::string& spec, const GltfLoadOptions& options) {
  if (spec.empty() && options.time)
    throw Error("the built-in scene has no animation: --time (and render's --frames) pose a glTF file's");
  if (spec.empty()) return load_default_scene();
  if (is_procedural_spec(spec) && options.time)
    throw Error(spec + ": a procedural scene has no animation: --time (and render's --frames) pose a glTF file's");
  if (spec.rfind("procedural:forest:", 0) == 0)
    return make_procedural_forest(spec, options.instances == InstancesMode::Flatten);
  if (is_procedural_spec(spec)) return make_procedural_scene(spec);
  const std::string ext = lowercase_extension(spec);
  if (ext == ".gltf" || ext == ".glb") return load_gltf(spec, options);
  if (options.time) throw Error(spec + ": --time poses a glTF file's animation; this file has none");
  if (ext == ".obj") return load_obj(spec, options);
  if (ext == ".ply") return load_ply(spec);
  constexpr const char* FORMATS = "vkrt reads .gltf, .glb, .obj and .ply files, and procedural: specs";
  std::error_code ec;
  if (std::filesystem::is_directory(spec, ec)) throw Error(spec + ": is a folder, not a scene file (" + FORMATS + ")");
  if (ext.empty()) throw Error(spec + ": has no file extension to tell its format (" + FORMATS + ")");
  throw Error(spec + ": unknown scene format '" + ext + "' (" + FORMATS + ")");
}

}  // namespace

Scene load_scene(const std::string& spec, const GltfLoadOptions& options) {
  Scene scene = load_any(spec, options);
  // Two levels asked of a scene of one mesh (OBJ, PLY, a procedural scene
  // but the forest, the default scene): its triangles, one instance. The
  // glTF loader keeps a file's own instances.
  const std::string ext = lowercase_extension(spec);
  const bool gltf = !spec.empty() && !is_procedural_spec(spec) && (ext == ".gltf" || ext == ".glb");
  if (options.instances == InstancesMode::TwoLevel && !gltf && !scene.instances && scene.triangle_count() > 0)
    scene.instances = std::make_shared<InstancedGeometry>(one_instance(scene));
  if (options.instances == InstancesMode::Flatten && scene.instances && !scene.positions.empty())
    scene.instances.reset();  // a procedural forest that flattens
  return scene;
}

uint64_t drawn_triangles(const Scene& scene) {
  return scene.instances ? scene.instances->triangle_count() : scene.triangle_count();
}

Bounds world_bounds(const Scene& scene) {
  if (scene.positions.empty() && scene.instances) return instanced_bounds(*scene.instances);
  return scene.bounds();
}

std::span<const glm::vec3> framing_points(const Scene& scene, std::vector<glm::vec3>& out) {
  if (!(scene.positions.empty() && scene.instances)) return scene.positions;
  const InstancedGeometry& g = *scene.instances;
  std::vector<Bounds> mesh_boxes(g.meshes.size());
  for (size_t m = 0; m < g.meshes.size(); ++m)
    for (const glm::vec3& p : g.meshes[m]) mesh_boxes[m].grow(p);
  out.clear();
  for (const MeshInstance& in : g.instances) {
    const Bounds b = instance_world_box(mesh_boxes[in.mesh], in.object_to_world);
    if (b.empty()) continue;
    for (int corner = 0; corner < 8; ++corner)
      out.push_back({(corner & 1) ? b.hi.x : b.lo.x, (corner & 2) ? b.hi.y : b.lo.y, (corner & 4) ? b.hi.z : b.lo.z});
  }
  return out;
}

std::string nothing_to_render(const Scene& scene) {
  if (scene.triangle_count() > 0 || (scene.instances && scene.instances->triangle_count() > 0)) return "";
  std::string why;
  if (scene.dropped_nonfinite > 0)
    why = (scene.dropped_nonfinite == 1 ? std::string("its only triangle")
                                        : "every one of its " + std::to_string(scene.dropped_nonfinite) + " triangles") +
          " has NaN, infinite or huge coordinates (dropped)";
  else if (scene.skipped_points_lines > 0)
    why = "it has only points and lines (" + std::to_string(scene.skipped_points_lines) +
          (scene.skipped_points_lines == 1 ? " primitive" : " primitives") + "), no triangles";
  else {
    const std::string ext = lowercase_extension(scene.source);
    why = ext == ".obj"   ? "it has no faces ('f' lines)"
          : ext == ".ply" ? "it has no faces (an empty or absent 'face' element)"
                          : "its scene draws no triangles (no mesh primitives with POSITION under its nodes)";
  }
  return (scene.source.empty() ? std::string("the scene") : scene.source) + ": nothing to render: " + why;
}

}  // namespace vkrt
