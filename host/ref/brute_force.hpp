// Double-precision brute-force reference: every ray against every triangle.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "bvh/bvh.hpp"
#include "scene/instances.hpp"
#include "ray.h"

namespace vkrt {

using gpu::Hit;
using gpu::Ray;

struct RefHit {
  double t = INFINITY;
  uint32_t prim = gpu::HIT_NONE;
  double u = 0, v = 0;
  // Smallest barycentric of the hit, scaled to [0,1]: how far inside its
  // triangle the ray passes (0 = on an edge).
  double margin = 0;
};

// Closest hit with t in [tmin, tmax]; at equal t the lower primitive id wins.
// The watertight test (Woop, Benthin & Wald, JCGT 2(1), 2013) in double:
// zero-area triangles never hit; rays with a NaN/inf origin, direction, tmin
// or NaN tmax (tmax = +inf is allowed) or a zero direction miss.
RefHit trace_reference(std::span<const glm::vec3> positions, const Ray& ray);

// trace_reference for many rays on `threads` std::threads (same results).
std::vector<RefHit> trace_reference_all(std::span<const glm::vec3> positions,
                                        std::span<const Ray> rays, unsigned threads = 2);

// The same exact reference, culled by a CPU SAH BVH whose boxes are tested in
// double with conservative padding: results identical to trace_reference
// (tested). Keeps a copy of the positions. reference_bvh.cpp.
// A hit filter: whether the triangle `prim` hit at barycentrics (u, v)
// counts (alpha-masked and stochastically transparent surfaces).
using RefHitFilter = std::function<bool(uint32_t prim, double u, double v)>;

class ReferenceBvh {
 public:
  // `culling`: the CPU builder of the culling BVH. The hits do not depend on
  // it (every box a ray touches is visited). sah-binned by default: its
  // trees cost within 1% of the sweep's (so they trace as fast) and build
  // about 3x faster (202,520 triangles: 104 ms against 305 ms on this
  // project's 2-core machine), which is most of a reference of a few
  // thousand rays.
  explicit ReferenceBvh(std::span<const glm::vec3> positions, CpuBuilder culling = CpuBuilder::SahBinned);
  RefHit trace(const Ray& ray) const;
  // The closest hit among those `accepts` lets count.
  RefHit trace(const Ray& ray, const RefHitFilter& accepts) const;
  std::vector<RefHit> trace_all(std::span<const Ray> rays, unsigned threads = 2) const;

 private:
  std::vector<glm::vec3> positions_;
  Bvh bvh_;
};

// Builds a ReferenceBvh and traces every ray (2 threads).
std::vector<RefHit> trace_reference_bvh(std::span<const glm::vec3> positions,
                                        std::span<const Ray> rays);

// --- The double-precision triangle test, shared by both references ----------
// A ray prepared for the watertight test: permutation and shear.
struct RefRay {
  bool valid = false;  // finite origin/direction/tmin, non-zero direction, tmax not NaN
  glm::dvec3 org{0.0}, dir{0.0};
  double tmin = 0, tmax = 0;
  int kx = 0, ky = 1, kz = 2;
  double sx = 0, sy = 0, sz = 0;
};
RefRay prepare_ref_ray(const Ray& ray);

// The unclipped solution for one triangle: signed barycentrics (b0 of v0, b1
// of v1, b2 of v2, summing to 1) and t. degenerate: zero area or det == 0.
struct RefSolution {
  bool degenerate = true;
  bool inside = false;  // the edge functions do not differ in sign (Woop et al.)
  double t = 0, b0 = 0, b1 = 0, b2 = 0;
  double min_bary() const { return std::min(b0, std::min(b1, b2)); }
};
RefSolution solve_ref_triangle(const RefRay& ray, const glm::vec3* v);
// A hit: not degenerate, inside, t in [tmin, tmax].
bool ref_accepts(const RefRay& ray, const RefSolution& s);

// Per-ray comparison of a float hit against the reference (HARD_CASES.md).
struct HitComparison {
  uint64_t rays = 0;
  uint64_t agree = 0;          // same primitive (or both miss)
  uint64_t ties = 0;           // different primitive at equal t (benign)
  uint64_t false_miss = 0;     // reference hits well inside a triangle, ours misses
  uint64_t false_hit = 0;      // reference misses, ours hits
  uint64_t wrong_prim = 0;     // different primitive and |dt| above tolerance
  uint64_t edge_ambiguous = 0; // disagreement decided by float rounding: at an edge, or at
                               // t ~ tmin with the origin on a surface
  double max_t_ulp = 0;        // on matching hits
  std::string summary() const;
  bool exact() const { return false_miss == 0 && false_hit == 0 && wrong_prim == 0; }
};

// `world_error`: an absolute distance by which the traced geometry and ray
// may differ from `positions` and `ray` (0: none, the one-level kernels'
// case). A disagreement that a shift of that size decides, at an edge seen
// along the ray or in t, is edge-ambiguous (two levels: two_level_world_error).
void compare_hit(std::span<const glm::vec3> positions, const Ray& ray, const Hit& ours,
                 const RefHit& ref, HitComparison& out, double world_error = 0.0);

// The world_error of rays traced in two levels (traverse_two_level.glsl)
// against the flattened triangles (scene/instances.hpp): the flattened
// vertices are float(M v), within 2^-24 |v| of the instanced geometry; the
// ray's origin o - T and its transform L^-1 round by about 4 float units of
// |o| + |T| in the mesh's space and its direction by 3, and a shift in the
// mesh's space is one up to cond(L) times larger in the world. With m the
// largest coordinate of the ray's origin and of the scene (|o|, |T|, |v|
// below it) and c the instances' largest cond(L): 16 (1 + c) 2^-24 m, about
// twice that sum. Zero (one level) by default.
struct TwoLevelDeviation {
  double scene_magnitude = 0;  // the scene's largest |coordinate| (instanced_bounds)
  double condition = 0;        // the instances' largest cond(L) (max_condition); 0: one level
  double at(const Ray& ray) const;
};
TwoLevelDeviation two_level_deviation(const InstancedGeometry& geometry);

// Primitive id of an any-hit result that says "occluded" without naming the
// primitive (Embree's rtcOccluded1).
inline constexpr uint32_t HIT_UNKNOWN_PRIM = gpu::HIT_NONE - 1;

// Per-ray comparison of an any-hit (shadow) result against the closest-hit
// reference: only occluded or not. A miss where the reference hits well
// inside a triangle is a false miss; a hit where the reference misses is a
// false hit unless the reported primitive is hit within float rounding
// (edge-ambiguous); an origin on a surface is edge-ambiguous.
void compare_occlusion(std::span<const glm::vec3> positions, const Ray& ray, const Hit& ours,
                       const RefHit& ref, HitComparison& out, double world_error = 0.0);

}  // namespace vkrt
