// The rays of `vkrt bench`, generated once per scene on the CPU so that every
// builder and every reference traces exactly the same rays, with the
// double-precision reference hits of each set.
#pragma once
#include <cstdint>
#include <vector>

#include "ref/brute_force.hpp"
#include "scene/scene.hpp"

namespace vkrt {

struct BenchRays {
  // primary: one ray per pixel centre of a width x height frontal camera
  // (frame_camera of the scene bounds for the width/height aspect), row by
  // row from the top.
  std::vector<Ray> primary;
  // shadow (any-hit): from each primary hit point, offset along the geometric
  // normal to the side the ray came from, towards the default light of
  // make_render_params; tmax = inf.
  std::vector<Ray> shadow;
  // diffuse: one cosine-weighted bounce from each primary hit point (same
  // origin as its shadow ray) about the normal facing the incoming ray;
  // deterministic for the seed and the ray index.
  std::vector<Ray> diffuse;
  // closeup: one ray per pixel centre of the same camera with its field of
  // view narrowed to the central CLOSEUP_FOV_FRACTION (tan of the half
  // angle): the object fills the image, most rays hit.
  std::vector<Ray> closeup;
  // ao (any-hit): one cosine-weighted ray from each primary hit (same origin
  // as its shadow ray, another random stream than diffuse) of length
  // 0.2 x the bounding-box diagonal, the render's default AO distance.
  std::vector<Ray> ao;
  // random: primary.size() / 4 rays between random points of the grown
  // bounds (random_rays with the seed): incoherent, many inside the scene.
  std::vector<Ray> random;
  std::vector<RefHit> primary_ref, shadow_ref, diffuse_ref, closeup_ref, ao_ref, random_ref;  // ReferenceBvh hits
};

inline constexpr float CLOSEUP_FOV_FRACTION = 0.35f;

// `camera`: instead of the frontal framing (primary, and closeup with its
// field of view narrowed); the secondary rays follow from its hits.
BenchRays make_bench_rays(const Scene& scene, uint32_t width, uint32_t height, uint32_t seed = 1,
                          const Camera* camera = nullptr);

// `count` rays between two points drawn uniformly (std::mt19937 of `seed`)
// from `bounds` grown by 10% of its extent on each side: direction b - a
// (not unit), tmin 0, tmax infinity. Many start outside the scene, many
// inside; the hard-case tests and `vkrt rays` use them.
std::vector<Ray> random_rays(const Bounds& bounds, uint32_t count, uint32_t seed);

// Hard cases (../shared/HARD_CASES.md) for any scene:
// edge_rays: `count` rays from the eye of make_bench_rays' camera aimed
// exactly at a corner or an edge midpoint of triangles drawn uniformly
// (std::mt19937 of `seed`): each passes through a shared edge or vertex,
// where a test that is not watertight can miss both triangles. Direction
// target - eye, tmax infinity.
std::vector<Ray> edge_rays(const Scene& scene, uint32_t width, uint32_t height, uint32_t count, uint32_t seed);
// nonfinite_rays: `count` rays whose origin or direction holds NaN or an
// infinity, in turn (each must end as a miss, in bounded time).
std::vector<Ray> nonfinite_rays(uint32_t count);

}  // namespace vkrt
