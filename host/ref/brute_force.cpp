// Double-precision reference: the watertight ray/triangle test of Woop,
// Benthin & Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013,
// evaluated in double against every triangle, and the per-ray comparison of
// a float hit against it (HARD_CASES.md).
#include "ref/brute_force.hpp"

#include "check.hpp"

#include <sstream>

#include "util/parallel_for.hpp"

namespace vkrt {

// --- The triangle test ----------------------------------------------------------
RefRay prepare_ref_ray(const Ray& ray) {
  RefRay r;
  r.org = glm::dvec3(glm::vec3(ray.origin_tmin));
  r.dir = glm::dvec3(glm::vec3(ray.dir_tmax));
  r.tmin = ray.origin_tmin.w;
  r.tmax = ray.dir_tmax.w;
  const bool finite = std::isfinite(r.org.x + r.org.y + r.org.z) &&
                      std::isfinite(r.dir.x + r.dir.y + r.dir.z) && std::isfinite(r.tmin);
  if (!finite || std::isnan(r.tmax) || r.dir == glm::dvec3(0.0)) return r;
  r.valid = true;
  // Permute so that z is the largest direction component; swap x and y to
  // keep the winding when that component is negative; shear to +z.
  const glm::dvec3 a = glm::abs(r.dir);
  r.kz = a.x >= a.y ? (a.x >= a.z ? 0 : 2) : (a.y >= a.z ? 1 : 2);
  r.kx = (r.kz + 1) % 3;
  r.ky = (r.kx + 1) % 3;
  if (r.dir[r.kz] < 0) std::swap(r.kx, r.ky);
  r.sx = r.dir[r.kx] / r.dir[r.kz];
  r.sy = r.dir[r.ky] / r.dir[r.kz];
  r.sz = 1.0 / r.dir[r.kz];
  return r;
}

RefSolution solve_ref_triangle(const RefRay& r, const glm::vec3* v) {
  RefSolution s;
  const glm::dvec3 p0(v[0]), p1(v[1]), p2(v[2]);
  if (glm::cross(p1 - p0, p2 - p0) == glm::dvec3(0.0)) return s;  // zero area
  const glm::dvec3 a = p0 - r.org, b = p1 - r.org, c = p2 - r.org;
  const double ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
  const double bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
  const double cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];
  // Edge functions from vertex pairs: a shared edge gives exactly opposite
  // (or equal) values in its two triangles, so no ray slips between them.
  const double u = cx * by - cy * bx;
  const double w1 = ax * cy - ay * cx;
  const double w2 = bx * ay - by * ax;
  const double det = u + w1 + w2;
  if (det == 0) return s;
  s.degenerate = false;
  s.inside = !((u < 0 || w1 < 0 || w2 < 0) && (u > 0 || w1 > 0 || w2 > 0));
  const double t = u * (r.sz * a[r.kz]) + w1 * (r.sz * b[r.kz]) + w2 * (r.sz * c[r.kz]);
  s.t = t / det;
  s.b0 = u / det;
  s.b1 = w1 / det;
  s.b2 = w2 / det;
  return s;
}

bool ref_accepts(const RefRay& r, const RefSolution& s) {
  return r.valid && !s.degenerate && s.inside && s.t >= r.tmin && s.t <= r.tmax;
}

// --- Brute force ------------------------------------------------------------------
RefHit trace_reference(std::span<const glm::vec3> positions, const Ray& ray) {
  RefHit best;
  const RefRay r = prepare_ref_ray(ray);
  if (!r.valid) return best;
  const size_t n = positions.size() / 3;
  for (size_t i = 0; i < n; ++i) {
    const RefSolution s = solve_ref_triangle(r, &positions[3 * i]);
    if (!ref_accepts(r, s) || !(s.t < best.t)) continue;  // in id order: lower id wins ties
    best = {s.t, static_cast<uint32_t>(i), s.b1, s.b2, s.min_bary()};
  }
  return best;
}

std::vector<RefHit> trace_reference_all(std::span<const glm::vec3> positions,
                                        std::span<const Ray> rays, unsigned threads) {
  std::vector<RefHit> hits(rays.size());
  parallel_for_interleaved(rays.size(), threads, [&](size_t i) { hits[i] = trace_reference(positions, rays[i]); });
  return hits;
}

// --- Comparison ---------------------------------------------------------------------
// Categories (per ray):
//   both miss, or the same primitive: agree (max_t_ulp: |t - t_ref| in float
//     ulps of t_ref).
//   ours misses, ref hits: false_miss if the reference passes more than
//     the edge tolerance (barycentric; edge_tolerance below: at least kEdge,
//     more for a triangle small against its distance from the origin)
//     inside its triangle, else edge_ambiguous.
//   ours hits, ref misses: edge_ambiguous if our triangle, solved in double,
//     is within the edge tolerance of its edges at (within tolerance) our t
//     and range, else false_hit.
//   different primitives: ties if |t - t_ref| <= tolerance and our triangle,
//     solved in double, contains the hit up to max(kNear, its edge tolerance)
//     (barycentric) at our t;
//     a wrong_prim if not (our t with another triangle's id); otherwise
//     edge_ambiguous if the disagreement is an edge graze (we went past a
//     reference hit on an edge, or hit our own triangle on its edge, and our
//     hit is plausible as above), else wrong_prim.
// Tolerance on t: 1e-5 |t_ref| (about 80 float ulps) plus 4 ulps of t_ref. It
// is relative to t only; a ray whose origin is far from its hit may need more.
namespace {

constexpr double kEdge = 1e-6;
constexpr double kNear = 1e-3;  // barycentric slack of a tie's own triangle

double ulp_float(double t) {
  const float f = std::fabs(static_cast<float>(t));
  return double(std::nextafter(f, INFINITY)) - double(f);
}

double t_tolerance(double t_ref) { return 1e-5 * std::fabs(t_ref) + 4 * ulp_float(t_ref); }

// How close to an edge (barycentric) a float test's answer is decided by
// rounding, for this ray, triangle and edge: the float watertight test first
// translates the vertices to the ray origin, rounding each coordinate by up
// to half an ulp of |v - o|, and decides the edges in coordinates of that
// size; moving a vertex by d moves barycentric i (vertex i's, whose zero is
// the edge opposite vertex i) by up to d over the height from vertex i onto
// that edge. Four float units of roundoff of the largest |v - o| coordinate
// over that height, and never below kEdge. Worked example: a 0.3-wide
// sphere facet (height 0.18 onto the edge in question) 212 units from the
// origin gives 4 x 2^-24 x 212 / 0.18 = 2.8e-4, where the float test was
// measured deciding a graze 3.3e-5 outside that edge (bench closeup rays on
// procedural:spheres:500000). A sliver's long edges get the sliver's small
// height only for its own barycentric, not for the other two.
// With a world_error (compare_hit), also that distance over the triangle's
// height seen along the ray (projected onto the plane across it: a grazing
// ray sees a thin triangle, where a small shift moves the barycentrics far).
double projected_height(const Ray& ray, const glm::dvec3* p, int vertex) {
  const glm::dvec3 d = glm::normalize(glm::dvec3(glm::vec3(ray.dir_tmax)));
  glm::dvec3 q[3];
  for (int k = 0; k < 3; ++k) q[k] = p[k] - glm::dot(p[k], d) * d;
  const glm::dvec3 a = q[(vertex + 1) % 3], b = q[(vertex + 2) % 3];
  const double base = glm::length(b - a);
  return base > 0 ? glm::length(glm::cross(b - a, q[vertex] - a)) / base : 0.0;
}

double edge_tolerance(const Ray& ray, const glm::vec3* v, int vertex, double world_error) {
  const glm::dvec3 o(glm::vec3(ray.origin_tmin)), p[3] = {glm::dvec3(v[0]), glm::dvec3(v[1]), glm::dvec3(v[2])};
  if (world_error > 0) {
    const double h = projected_height(ray, p, vertex);
    const double shifted = h > 0 ? world_error / h : INFINITY;
    return std::max(shifted, edge_tolerance(ray, v, vertex, 0.0));
  }
  double reach = 0;
  for (const glm::dvec3& q : p)
    reach = std::max({reach, std::fabs(q.x - o.x), std::fabs(q.y - o.y), std::fabs(q.z - o.z)});
  const double twice_area = glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
  const double opposite = glm::length(p[(vertex + 2) % 3] - p[(vertex + 1) % 3]);
  const double height = opposite > 0 ? twice_area / opposite : 0.0;
  if (!(height > 0) || !std::isfinite(reach)) return kEdge;
  return std::max(kEdge, 4.0 * 0x1p-24 * reach / height);
}

// The vertex whose barycentric is the smallest (the edge the hit is nearest).
int nearest_edge(double b0, double b1, double b2) { return b0 <= b1 && b0 <= b2 ? 0 : (b1 <= b2 ? 1 : 2); }

// The tolerance at the reference hit's nearest edge (RefHit: u = b1, v = b2).
double ref_edge_tolerance(const Ray& ray, std::span<const glm::vec3> positions, const RefHit& ref, double world_error) {
  return edge_tolerance(ray, &positions[3 * size_t(ref.prim)], nearest_edge(1.0 - ref.u - ref.v, ref.u, ref.v),
                        world_error);
}

double own_edge_tolerance(const Ray& ray, const glm::vec3* v, const RefSolution& own, double world_error) {
  return edge_tolerance(ray, v, nearest_edge(own.b0, own.b1, own.b2), world_error);
}

// How far along the ray a shift of world_error moves a hit on the
// triangle's plane: world_error / |d . n| (n its unit normal).
double world_t_tolerance(const Ray& ray, const glm::vec3* v, double world_error) {
  if (!(world_error > 0)) return 0.0;
  const glm::dvec3 n = glm::cross(glm::dvec3(v[1]) - glm::dvec3(v[0]), glm::dvec3(v[2]) - glm::dvec3(v[0]));
  const double dn = std::fabs(glm::dot(glm::dvec3(glm::vec3(ray.dir_tmax)), n)), len = glm::length(n);
  return dn > 0 ? world_error * len / dn : INFINITY;
}

bool plausible(const RefRay& r, const RefSolution& own, double t, double edge, double t_extra) {
  const double tol = t_tolerance(own.t) + t_extra;
  return r.valid && !own.degenerate && own.min_bary() >= -edge && std::fabs(own.t - t) <= tol &&
         own.t >= r.tmin - tol && own.t <= r.tmax + tol;
}

}  // namespace

// How close to tmin a hit must be for float rounding of the ray origin to
// decide it (a ray starting on a surface): 8 float ulps of the origin's
// largest coordinate, in units of t.
double origin_t_tolerance(const Ray& ray) {
  glm::dvec3 o(ray.origin_tmin), d(ray.dir_tmax);
  double extent = std::max({std::fabs(o.x), std::fabs(o.y), std::fabs(o.z), 1e-30});
  return 8.0 * ulp_float(extent) / std::max(glm::length(d), 1e-300);
}

void compare_hit(std::span<const glm::vec3> positions, const Ray& ray, const Hit& ours,
                 const RefHit& ref, HitComparison& out, double world_error) {
  out.rays++;
  const bool ours_hit = ours.prim != gpu::HIT_NONE, ref_hit = ref.prim != gpu::HIT_NONE;
  const double near_origin = double(ray.origin_tmin.w) + origin_t_tolerance(ray);
  const bool origin_on_surface = (ref_hit && ref.t <= near_origin) || (ours_hit && double(ours.t) <= near_origin);
  if (!ours_hit && !ref_hit) {
    out.agree++;
  } else if (origin_on_surface && ours.prim != ref.prim) {
    out.edge_ambiguous++;  // decided by the rounding of the origin, not by the traversal
  } else if (!ours_hit) {
    (ref.margin > ref_edge_tolerance(ray, positions, ref, world_error) ? out.false_miss : out.edge_ambiguous)++;
  } else if (ours.prim >= positions.size() / 3 || !std::isfinite(ours.t)) {
    (ref_hit ? out.wrong_prim : out.false_hit)++;
  } else if (ours.prim == ref.prim) {
    out.agree++;
    if (!origin_on_surface)
      out.max_t_ulp = std::max(out.max_t_ulp, std::fabs(double(ours.t) - ref.t) / ulp_float(ref.t));
  } else {
    const RefRay r = prepare_ref_ray(ray);
    const glm::vec3* own_v = &positions[3 * size_t(ours.prim)];
    const RefSolution own = solve_ref_triangle(r, own_v);
    const double own_edge = own_edge_tolerance(ray, own_v, own, world_error);
    const double own_t_extra = world_t_tolerance(ray, own_v, world_error);
    const double ref_t_extra = ref_hit ? world_t_tolerance(ray, &positions[3 * size_t(ref.prim)], world_error) : 0.0;
    const bool ok = plausible(r, own, ours.t, own_edge, own_t_extra);
    if (!ref_hit) {
      (ok ? out.edge_ambiguous : out.false_hit)++;
    } else if (std::fabs(double(ours.t) - ref.t) <= t_tolerance(ref.t) + origin_t_tolerance(ray) + ref_t_extra) {
      // Same t: a tie where our triangle's plane passes through the hit and
      // the hit lies on it up to rounding; a wrong primitive else.
      // The slack is the larger of kNear and the edge tolerance of our
      // triangle: a sliver's rounding reaches further in barycentrics (a ray
      // through the float midpoint of a sliver's long edge).
      const bool on_own = !own.degenerate && own.min_bary() >= -std::max(kNear, own_edge) &&
                          std::fabs(own.t - double(ours.t)) <= t_tolerance(own.t) + origin_t_tolerance(ray) + own_t_extra;
      (on_own ? out.ties : out.wrong_prim)++;
    } else {
      const bool graze = ours.t > ref.t ? ref.margin <= ref_edge_tolerance(ray, positions, ref, world_error)
                                        : own.min_bary() <= own_edge;
      (ok && graze ? out.edge_ambiguous : out.wrong_prim)++;
    }
  }
}

void compare_occlusion(std::span<const glm::vec3> positions, const Ray& ray, const Hit& ours,
                       const RefHit& ref, HitComparison& out, double world_error) {
  out.rays++;
  const bool ours_hit = ours.prim != gpu::HIT_NONE, ref_hit = ref.prim != gpu::HIT_NONE;
  if (ours_hit == ref_hit) {
    out.agree++;
  } else if ((ref_hit && ref.t <= double(ray.origin_tmin.w) + origin_t_tolerance(ray)) ||
             (ours_hit && double(ours.t) <= double(ray.origin_tmin.w) + origin_t_tolerance(ray))) {
    out.edge_ambiguous++;  // the occluder is the surface the origin lies on (as compare_hit rules)
  } else if (!ours_hit) {
    (ref.margin > ref_edge_tolerance(ray, positions, ref, world_error) ? out.false_miss : out.edge_ambiguous)++;
  } else if (ours.prim >= positions.size() / 3) {  // unknown primitive (or out of range)
    out.false_hit++;
  } else {
    const RefRay r = prepare_ref_ray(ray);
    const RefSolution own = solve_ref_triangle(r, &positions[3 * size_t(ours.prim)]);
    const glm::vec3* own_v = &positions[3 * size_t(ours.prim)];
    (plausible(r, own, ours.t, own_edge_tolerance(ray, own_v, own, world_error),
               world_t_tolerance(ray, own_v, world_error))
         ? out.edge_ambiguous
         : out.false_hit)++;
  }
}

double TwoLevelDeviation::at(const Ray& ray) const {
  if (!(condition > 0)) return 0.0;
  // Bounded by instance_problem (condition <= 10^4): an unbounded error would pass every ray.
  CHECK_MSG(std::isfinite(condition) && condition <= kMaxInstanceCondition,
            "two levels: an instance's condition number " + std::to_string(condition) + " is beyond 10^4");
  const glm::dvec3 o(glm::vec3(ray.origin_tmin));
  const double m = std::max({scene_magnitude, std::fabs(o.x), std::fabs(o.y), std::fabs(o.z)});
  return std::isfinite(m) ? 16.0 * (1.0 + condition) * 0x1p-24 * m : 0.0;
}

TwoLevelDeviation two_level_deviation(const InstancedGeometry& geometry) {
  const Bounds b = instanced_bounds(geometry);
  double m = 0;
  if (!b.empty())
    for (int k = 0; k < 3; ++k) m = std::max({m, std::fabs(double(b.lo[k])), std::fabs(double(b.hi[k]))});
  return {m, max_condition(geometry)};
}

std::string HitComparison::summary() const {
  std::ostringstream s;
  s << "rays=" << rays << " agree=" << agree << " ties=" << ties << " false_miss=" << false_miss
    << " false_hit=" << false_hit << " wrong_prim=" << wrong_prim
    << " edge_ambiguous=" << edge_ambiguous << " max_t_ulp=" << max_t_ulp;
  return s.str();
}

}  // namespace vkrt
