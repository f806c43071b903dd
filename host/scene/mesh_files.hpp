// Wavefront OBJ and PLY files into the scene model, beside glTF
// (gltf_loader.hpp), with the same rules: triangles in file order, one
// triangle per face (polygons as fans from their first corner), triangles
// with a coordinate that is NaN, infinite or beyond 1.8e18 dropped and
// counted, points and lines skipped and counted, one vkrt::Error naming the
// file and the problem for a malformed file. Neither format carries
// physically based materials, so their default material is white,
// dielectric (metallic 0) and rough (roughness 1), not glTF's metal.
//
// OBJ (tinyobjloader): v, vn, vt, f, o/g, usemtl, mtllib. MTL: Kd the
// linear base-colour factor (white when absent), map_Kd its texture (sRGB,
// like glTF's; relative to the MTL file's folder),
// d/Tr < 1 alpha BLEND, Ke emission, Pm metallic, Pr roughness when above
// 0, else roughness from the Phong exponent Ns (alpha = sqrt(2 / (Ns + 2)),
// roughness = sqrt(alpha)). mtllib and map_Kd files must lie inside the
// OBJ's folder unless allow_external_paths; a texture that cannot be read
// is a warning (an error with strict), as for glTF.
//
// PLY (ASCII, binary little and big endian): element vertex with x, y, z
// (any numeric type) and optionally nx, ny, nz; element face with a list
// vertex_indices (or vertex_index); other elements and properties are
// skipped.
#pragma once
#include <string>

#include "scene/gltf_loader.hpp"
#include "scene/scene.hpp"

namespace vkrt {

Scene load_obj(const std::string& path, const GltfLoadOptions& options = {});
Scene load_ply(const std::string& path);

}  // namespace vkrt
