// Procedural scenes for scale series, named by a scene spec instead of a file:
//   procedural:spheres:N[:SEED]  about N triangles: randomly placed, randomly
//                                sized closed tessellated spheres (1216 triangles each)
//                                in a cube of side 100
//   procedural:terrain:N[:SEED]  exactly N triangles of a displaced height field
//                                over [0, 100]^2 in x-y facing +z (sum of random
//                                sine waves, about +-10), row by row
//   procedural:stadium:N[:SEED]  the teapot in a stadium: a dense object of
//                                about N triangles, 2 units across (a body and
//                                a handle), amid a stadium 2000 units across of
//                                1,026 large triangles (field and tiers)
//   procedural:forest:N[:SEED]   N instances of one tree of 98,240 triangles
//                                (a trunk and a canopy of spheres, 2 units tall)
//                                on a jittered grid 2 units apart in x-z, turned
//                                about +y, 0.7 to 1.3 times its size, one in eight
//                                mirrored: Scene::instances (two levels), and
//                                flattened as make_procedural_forest says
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

// The forest: up to 43,000 trees (4.22e9 triangles, below the 2^32 of a
// hit's primitive id; 10,180 trees are 10^9). Also flattened
// (Scene::positions) when it has at most 2^24 triangles (170 trees), or
// when `must_flatten` (refused beyond 2^28, 2,732 trees);
// make_procedural_scene flattens.
inline constexpr uint64_t kMaxForestTrees = 43000;
inline constexpr uint64_t kForestFlattenedUpTo = uint64_t(1) << 24;
Scene make_procedural_forest(const std::string& spec, bool must_flatten);
uint64_t forest_tree_triangles();  // 98,240

}  // namespace vkrt
