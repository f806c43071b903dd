#include "scene/load_scene.hpp"

#include "check.hpp"
#include "io/output_path.hpp"
#include "scene/default_scene.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/mesh_files.hpp"
#include "scene/procedural.hpp"

namespace vkrt {

Scene load_scene(const std::string& spec, const GltfLoadOptions& options) {
  if (spec.empty()) return load_default_scene();
  if (is_procedural_spec(spec)) return make_procedural_scene(spec);
  const std::string ext = lowercase_extension(spec);
  if (ext == ".gltf" || ext == ".glb") return load_gltf(spec, options);
  if (ext == ".obj") return load_obj(spec, options);
  if (ext == ".ply") return load_ply(spec);
  throw Error(spec + ": unknown scene format '" + ext +
              "' (vkrt reads .gltf, .glb, .obj and .ply files, and procedural: specs)");
}

}  // namespace vkrt
