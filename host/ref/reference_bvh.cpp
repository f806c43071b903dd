// The exact reference, accelerated: a CPU SAH BVH culls triangles, and the
// survivors go through the same double-precision watertight test as
// trace_reference, with the same order (t, then primitive id). Culling is
// only ever conservative, so the result equals brute force:
//  * boxes are tested in double and padded by 1e-6 of the magnitude of the
//    box and ray origin coordinates (far more than the rounding of the
//    double triangle test, about 1e-16 of those magnitudes), and the slab
//    interval by 1e-9 of its ends (cf. Ize, "Robust BVH Ray Traversal",
//    JCGT 2(2), 2013, for the float version of this argument);
//  * a subtree is pruned only when its padded entry t is strictly beyond the
//    best hit, so an equal-t hit with a lower id is still found.
#include <array>

#include "check.hpp"
#include "ref/brute_force.hpp"
#include "util/parallel_for.hpp"

namespace vkrt {
namespace {

double max_abs(const glm::dvec3& v) { return std::max(std::fabs(v.x), std::max(std::fabs(v.y), std::fabs(v.z))); }

// Entry t of the padded box along the ray, clipped to [tmin, tlimit]; or
// +inf if the ray misses it.
double enter_box(const RefRay& r, const ChildBox& c, double tlimit) {
  const glm::dvec3 lo(c.lo), hi(c.hi);
  const double pad = 1e-6 * (std::max(max_abs(lo), max_abs(hi)) + max_abs(r.org)) + 1e-300;
  double tn = r.tmin, tf = tlimit;
  for (int k = 0; k < 3; ++k) {
    const double l = lo[k] - pad, h = hi[k] + pad;
    if (r.dir[k] == 0) {
      if (r.org[k] < l || r.org[k] > h) return INFINITY;
      continue;
    }
    double t0 = (l - r.org[k]) / r.dir[k], t1 = (h - r.org[k]) / r.dir[k];
    if (t0 > t1) std::swap(t0, t1);
    tn = std::max(tn, t0 - 1e-9 * std::fabs(t0));
    tf = std::min(tf, t1 + 1e-9 * std::fabs(t1));
  }
  return tn <= tf ? tn : INFINITY;
}

bool is_empty_child(const ChildBox& c) { return c.count == 0 && c.ref == gpu::BVH_EMPTY; }

}  // namespace

ReferenceBvh::ReferenceBvh(std::span<const glm::vec3> positions, CpuBuilder culling)
    : positions_(positions.begin(), positions.end()), bvh_(build_cpu_bvh(make_build_input(positions_), culling)) {}

RefHit ReferenceBvh::trace(const Ray& ray) const { return trace(ray, RefHitFilter()); }

RefHit ReferenceBvh::trace(const Ray& ray, const RefHitFilter& accepts) const {
  RefHit best;
  const RefRay r = prepare_ref_ray(ray);
  if (!r.valid || bvh_.nodes.empty()) return best;
  auto leaf = [&](const ChildBox& c) {
    for (uint32_t k = c.ref; k < c.ref + c.count; ++k) {
      const uint32_t id = bvh_.prim_ids[k];
      const RefSolution s = solve_ref_triangle(r, &positions_[3 * size_t(id)]);
      if (!ref_accepts(r, s)) continue;
      if (accepts && !accepts(id, s.b1, s.b2)) continue;
      if (s.t < best.t || (s.t == best.t && id < best.prim))
        best = {s.t, id, s.b1, s.b2, s.min_bary()};
    }
  };
  // Depth <= BVH_MAX_DEPTH and at most one entry is left per level.
  std::array<uint32_t, 2 * gpu::BVH_MAX_DEPTH + 2> stack;
  size_t top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const BvhNode& node = bvh_.nodes[stack[--top]];
    double tn[2];
    for (int s = 0; s < 2; ++s) {
      const ChildBox& c = node.child[s];
      tn[s] = is_empty_child(c) ? INFINITY : enter_box(r, c, std::min(r.tmax, best.t));
    }
    // Far child first: a leaf is intersected at once, an internal child is
    // pushed, so the nearer internal child is popped next.
    const int first = tn[1] < tn[0] ? 1 : 0;
    for (int s : {1 - first, first}) {
      const ChildBox& c = node.child[s];
      if (tn[s] == INFINITY) continue;
      if (c.count > 0) {
        leaf(c);
      } else {
        CHECK(top < stack.size());
        stack[top++] = c.ref;
      }
    }
  }
  return best;
}

std::vector<RefHit> ReferenceBvh::trace_all(std::span<const Ray> rays, unsigned threads) const {
  std::vector<RefHit> hits(rays.size());
  parallel_for_interleaved(rays.size(), threads, [&](size_t i) { hits[i] = trace(rays[i]); });
  return hits;
}

std::vector<RefHit> trace_reference_bvh(std::span<const glm::vec3> positions,
                                        std::span<const Ray> rays) {
  return ReferenceBvh(positions).trace_all(rays);
}

}  // namespace vkrt
