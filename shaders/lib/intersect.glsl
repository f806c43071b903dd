// Ray/triangle and ray/box tests used by every traversal. Which ones a
// kernel runs is set by two specialization constants (intersect_tests.h):
// the exact tests by default, the fast ones for measuring (bench --numerics).
#ifndef VKRT_INTERSECT_GLSL
#define VKRT_INTERSECT_GLSL
#include "intersect_tests.h"

layout(constant_id = INTERSECT_SPEC_TRI_TEST) const uint TRI_TEST = TRI_TEST_WATERTIGHT;
layout(constant_id = INTERSECT_SPEC_BOX_TEST) const uint BOX_TEST = BOX_TEST_ROBUST;

// Per-ray setup of the ray/triangle test: the watertight test's permutation
// and shear (Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection",
// JCGT 2(1), 2013); Moller-Trumbore's needs only the origin and direction.
struct TriangleRay {
  vec3 origin;
  vec3 dir;  // Moller-Trumbore only
  ivec3 k;   // permutation: k.z = dominant axis of the direction
  vec3 s;    // shear constants Sx, Sy, Sz
};

TriangleRay make_triangle_ray(vec3 origin, vec3 dir) {
  TriangleRay r;
  r.dir = dir;
  vec3 a = abs(dir);
  int kz = (a.x >= a.y && a.x >= a.z) ? 0 : (a.y >= a.z ? 1 : 2);
  int kx = (kz + 1) % 3;
  int ky = (kx + 1) % 3;
  if (dir[kz] < 0.0) { int t = kx; kx = ky; ky = t; }  // keep the winding
  r.origin = origin;
  r.k = ivec3(kx, ky, kz);
  r.s = vec3(dir[kx] / dir[kz], dir[ky] / dir[kz], 1.0 / dir[kz]);
  return r;
}

// The rounding error of a * b, exactly: a * b = round(a * b) + product_error(a, b).
// Dekker's product (1971) with Veltkamp's split of each factor into 12 high
// and 12 low bits, so every partial product is exact; IEEE operations in
// order (`precise`), no fma needed (a driver may lower fma to a multiply
// and an add). Exact for |a|, |b| below 2^115 and products above 2^-100:
// scene coordinates are capped far below (HARD_CASES.md).
float product_error(float a, float b) {
  precise float p = a * b;
  precise float sa = 4097.0 * a;
  precise float ah = sa - (sa - a);
  precise float al = a - ah;
  precise float sb = 4097.0 * b;
  precise float bh = sb - (sb - b);
  precise float bl = b - bh;
  precise float error = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
  return error;
}

// Returns true on a hit with t in [tmin, tmax]; t, u (weight of v1), v (weight of v2).
// `precise` keeps the edge functions unfused, so that a shared edge is evaluated
// bit-identically (negated) in both of its triangles: no leaks.
bool intersect_triangle_watertight(TriangleRay r, vec3 v0, vec3 v1, vec3 v2, float tmin, float tmax,
                                   out float t, out float u, out float v) {
  precise vec3 A = v0 - r.origin;
  precise vec3 B = v1 - r.origin;
  precise vec3 C = v2 - r.origin;
  precise float Ax = A[r.k.x] - r.s.x * A[r.k.z];
  precise float Ay = A[r.k.y] - r.s.y * A[r.k.z];
  precise float Bx = B[r.k.x] - r.s.x * B[r.k.z];
  precise float By = B[r.k.y] - r.s.y * B[r.k.z];
  precise float Cx = C[r.k.x] - r.s.x * C[r.k.z];
  precise float Cy = C[r.k.y] - r.s.y * C[r.k.z];
  precise float U = Cx * By - Cy * Bx;
  precise float V = Ax * Cy - Ay * Cx;
  precise float W = Bx * Ay - By * Ax;
  // An edge function of exactly 0 may be two different products rounded to
  // the same float: a ray far (in its sheared coordinates) from a sliver
  // whose vertices are nearly collinear with it. Taken as 0 ("on the edge")
  // it lets the ray hit the sliver on a vertex it misses by far (seen: rays
  // 0.3 away from slivers of area 1e-11 in the split square, where a box
  // test did not cull them). Woop et al. recompute such a value in double.
  // Here the two rounded products are equal, so the exact value is the
  // difference of their rounding errors, which product_error gives
  // exactly: its rounded difference has the exact value's sign, and is 0
  // only when the products are exactly equal. Both triangles of a shared
  // edge compute the same errors, so they still decide the edge alike.
  // Worked example (split square, ray down at (0.3242, 0.2070)): V rounds
  // to 0 from products of 0.0406; the exact V is -1.34e-9, and so is the
  // difference of the errors: V < 0 < U, a miss.
  if (U == 0.0) U = product_error(Cx, By) - product_error(Cy, Bx);
  if (V == 0.0) V = product_error(Ax, Cy) - product_error(Ay, Cx);
  if (W == 0.0) W = product_error(Bx, Ay) - product_error(By, Ax);
  if ((U < 0.0 || V < 0.0 || W < 0.0) && (U > 0.0 || V > 0.0 || W > 0.0)) return false;
  precise float det = U + V + W;
  if (det == 0.0) return false;
  precise float T = U * (r.s.z * A[r.k.z]) + V * (r.s.z * B[r.k.z]) + W * (r.s.z * C[r.k.z]);
  float inv_det = 1.0 / det;
  t = T * inv_det;
  if (!(t >= tmin && t <= tmax)) return false;
  u = V * inv_det;
  v = W * inv_det;
  return true;
}

// Moller and Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection"
// (1997), as fast kernels write it: edge vectors from v0, determinant and
// barycentrics by cross and dot products (the compiler may fuse them), no
// epsilon (only det == 0 is rejected). Not watertight: the edge v1-v2 is
// tested through u + v <= 1 in one triangle and through u or v >= 0 in its
// neighbour, rounded differently, so rays through it can miss both.
bool intersect_triangle_moller(TriangleRay r, vec3 v0, vec3 v1, vec3 v2, float tmin, float tmax,
                               out float t, out float u, out float v) {
  vec3 e1 = v1 - v0;
  vec3 e2 = v2 - v0;
  vec3 p = cross(r.dir, e2);
  float det = dot(e1, p);
  if (det == 0.0) return false;
  float inv_det = 1.0 / det;
  vec3 s = r.origin - v0;
  u = dot(s, p) * inv_det;
  if (u < 0.0 || u > 1.0) return false;
  vec3 q = cross(s, e1);
  v = dot(r.dir, q) * inv_det;
  if (v < 0.0 || u + v > 1.0) return false;
  t = dot(e2, q) * inv_det;
  return t >= tmin && t <= tmax;
}

// The ray/triangle test TRI_TEST selects (folded at pipeline creation).
bool intersect_triangle(TriangleRay r, vec3 v0, vec3 v1, vec3 v2, float tmin, float tmax, out float t, out float u,
                        out float v) {
  if (TRI_TEST == TRI_TEST_MOLLER) return intersect_triangle_moller(r, v0, v1, v2, tmin, tmax, t, u, v);
  return intersect_triangle_watertight(r, v0, v1, v2, tmin, tmax, t, u, v);
}

// Per-ray setup of the slab test. Direction components below FLT_MIN
// (zero, -0, denormals) count as zero: the ray is parallel to that slab.
struct SlabRay {
  vec3 origin;
  vec3 inv_dir;     // 1 / dir where not parallel (finite), else 0; BOX_TEST_FAST: 1 / dir (may be inf)
  vec3 origin_scaled;  // BOX_TEST_FAST: origin * inv_dir, for one fma per slab
  bvec3 parallel;   // dir component counted as zero
};

const float FLT_MIN_NORMAL = 1.17549435e-38;

SlabRay make_slab_ray(vec3 origin, vec3 dir) {
  SlabRay r;
  r.origin = origin;
  r.parallel = lessThan(abs(dir), vec3(FLT_MIN_NORMAL));
  r.inv_dir = BOX_TEST == BOX_TEST_FAST ? 1.0 / dir : mix(1.0 / dir, vec3(0.0), r.parallel);
  r.origin_scaled = r.origin * r.inv_dir;
  return r;
}

// Robust slab test (Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013): far
// distances are scaled by 1 + 2 gamma(3) so rounding cannot cull a box the
// ray touches; (b - o) * inv_d avoids the cancellation of fma(b, inv_d, -o * inv_d).
// A slab parallel to the ray contains it for all t when lo <= o <= hi
// (inclusive: a ray in a face plane is inside), and for no t otherwise;
// selects, not min/max, keep NaN and 0 * inf out of the comparison.
const float ROBUST_FAR_SCALE = 1.0000003576278687;  // 1 + 2 * gamma(3), gamma(n) = n eps / (1 - n eps)
const float ROBUST_FAR_SCALE_NEGATIVE = 0.9999996423721313;  // 1 - 2 * gamma(3): widens a negative tfar
const float INF = 1.0 / 0.0;

// [t0, t1]: the part of [tmin, tmax] the ray spends in the closed box, t1
// widened outwards (tmin may be negative); flat boxes give t0 == t1.
bool clip_ray_to_box(SlabRay r, vec3 lo, vec3 hi, float tmin, float tmax, out float t0, out float t1) {
  vec3 a = (lo - r.origin) * r.inv_dir;
  vec3 b = (hi - r.origin) * r.inv_dir;
  bvec3 inside = bvec3(uvec3(greaterThanEqual(r.origin, lo)) & uvec3(lessThanEqual(r.origin, hi)));
  vec3 tn = mix(min(a, b), mix(vec3(INF), vec3(-INF), inside), r.parallel);
  vec3 tf = mix(max(a, b), mix(vec3(-INF), vec3(INF), inside), r.parallel);
  t0 = max(max(tn.x, tn.y), max(tn.z, tmin));
  t1 = min(min(tf.x, tf.y), min(tf.z, tmax));
  t1 *= t1 >= 0.0 ? ROBUST_FAR_SCALE : ROBUST_FAR_SCALE_NEGATIVE;
  return t0 <= t1;
}

bool intersect_box(SlabRay r, vec3 lo, vec3 hi, float tmin, float tmax, out float tnear) {
  float tfar;
  return clip_ray_to_box(r, lo, hi, tmin, tmax, tnear, tfar);
}

// intersect_box for a ray with no direction component below FLT_MIN (every
// ray but the axis-parallel ones): inv_dir is finite and nonzero, so t0 and
// t1 are never NaN and the parallel selects drop out. Same result, bit for
// bit, as intersect_box for such a ray.
bool intersect_box_oblique(SlabRay r, vec3 lo, vec3 hi, float tmin, float tmax, out float tnear) {
  vec3 t0 = (lo - r.origin) * r.inv_dir;
  vec3 t1 = (hi - r.origin) * r.inv_dir;
  vec3 tn = min(t0, t1);
  vec3 tf = max(t0, t1);
  tnear = max(max(tn.x, tn.y), max(tn.z, tmin));
  float tfar = min(min(tf.x, tf.y), min(tf.z, tmax));
  tfar *= tfar >= 0.0 ? ROBUST_FAR_SCALE : ROBUST_FAR_SCALE_NEGATIVE;
  return tnear <= tfar;
}

// The plain slab test of fast kernels (BOX_TEST_FAST): t = fma(b, 1/d, -o/d),
// which cancels far from the origin; 1/0 = inf, and 0 * inf = NaN for an
// origin on a slab plane, left to min/max (undefined for NaN in GLSL); no
// margin on tfar, so rounding can cull a box a grazing ray touches.
bool intersect_box_fast(SlabRay r, vec3 lo, vec3 hi, float tmin, float tmax, out float tnear) {
  vec3 t0 = fma(lo, r.inv_dir, -r.origin_scaled);
  vec3 t1 = fma(hi, r.inv_dir, -r.origin_scaled);
  vec3 tn = min(t0, t1);
  vec3 tf = max(t0, t1);
  tnear = max(max(tn.x, tn.y), max(tn.z, tmin));
  float tfar = min(min(tf.x, tf.y), min(tf.z, tmax));
  return tnear <= tfar;
}

// The box test of a ray whose parallel components are known: `has_parallel`
// is any(r.parallel), decided once per ray, so a subgroup of oblique rays
// takes the short test. BOX_TEST selects the fast test instead.
bool intersect_box(SlabRay r, bool has_parallel, vec3 lo, vec3 hi, float tmin, float tmax, out float tnear) {
  if (BOX_TEST == BOX_TEST_FAST) return intersect_box_fast(r, lo, hi, tmin, tmax, tnear);
  if (has_parallel) return intersect_box(r, lo, hi, tmin, tmax, tnear);
  return intersect_box_oblique(r, lo, hi, tmin, tmax, tnear);
}

#endif
