// One entry point for every kind of scene a command accepts.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "scene/gltf_loader.hpp"
#include "scene/scene.hpp"

namespace vkrt {

// A .gltf/.glb, .obj or .ply path (by its extension, in any case;
// mesh_files.hpp), a procedural: spec (scene/procedural.hpp), or, for an
// empty string, the built-in default scene. Another extension is an error
// naming the formats vkrt reads.
Scene load_scene(const std::string& spec, const GltfLoadOptions& options = {});

// For a scene without triangles, why nothing of it can be rendered, as
// "SOURCE: nothing to render: every one of its 12 triangles has NaN,
// infinite or huge coordinates" (or: only points and lines; no triangles,
// with what the format calls them: OBJ 'f' lines, PLY faces, glTF mesh
// primitives in its scene); "" when it has triangles. The commands refuse
// such a scene (exit 1) unless --allow-empty.
std::string nothing_to_render(const Scene& scene);

// The triangles the scene draws: its instances' (flattened count) when it
// kept them, else its triangles.
uint64_t drawn_triangles(const Scene& scene);

// The scene's world box: its triangles', or for a scene without a
// flattened form (a large procedural forest) its instances' world boxes'.
Bounds world_bounds(const Scene& scene);
// The points automatic framing fits the view to: the triangles' corners,
// or (no flattened form) the corners of every instance's world box, made
// in `storage`.
std::span<const glm::vec3> framing_points(const Scene& scene, std::vector<glm::vec3>& storage);

}  // namespace vkrt
