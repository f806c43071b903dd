// Procedural scenes for scale series, named by a scene spec instead of a file:
//   procedural:spheres:N[:SEED]  about N triangles: randomly placed, randomly
//                                sized closed tessellated spheres (1248 triangles each)
//                                in a cube of side 100
//   procedural:terrain:N[:SEED]  exactly N triangles of a displaced height field
//                                over [0, 100]^2 in x-y facing +z (sum of random
//                                sine waves, about +-10), row by row
//   procedural:stadium:N[:SEED]  the teapot in a stadium: a dense object of
//                                about N triangles, 2 units across (a body and
//                                a handle), amid a stadium 2000 units across of
//                                1,026 large triangles (field and tiers)
// Deterministic for a seed (default 1).
#pragma once
#include <string>

#include "scene/scene.hpp"

namespace vkrt {

bool is_procedural_spec(const std::string& spec);
// Throws vkrt::Error naming the spec when it is malformed or asks for more
// than 2^28 triangles. `time` in [0, 1] deforms a terrain (its waves move;
// the triangles and their order stay): the frames of `bench --refit`.
Scene make_procedural_scene(const std::string& spec, float time = 0.0f);

}  // namespace vkrt
