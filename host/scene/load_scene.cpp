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
    scene.instances = std::make_shared<InstancedGeometry>(one_instance(scene.positions));
  if (options.instances == InstancesMode::Flatten && scene.instances && !scene.positions.empty())
    scene.instances.reset();  // a procedural forest that flattens
  return scene;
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
