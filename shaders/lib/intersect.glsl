// Ray/triangle and ray/box tests used by every traversal.
#ifndef VKRT_INTERSECT_GLSL
#define VKRT_INTERSECT_GLSL

// Per-ray setup of the watertight ray/triangle test
// (Woop, Benthin, Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013).
struct WatertightRay {
  vec3 origin;
  ivec3 k;   // permutation: k.z = dominant axis of the direction
  vec3 s;    // shear constants Sx, Sy, Sz
};

WatertightRay make_watertight_ray(vec3 origin, vec3 dir) {
  WatertightRay r;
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

// Returns true on a hit with t in [tmin, tmax]; t, u (weight of v1), v (weight of v2).
// `precise` keeps the edge functions unfused, so that a shared edge is evaluated
// bit-identically (negated) in both of its triangles: no leaks.
bool intersect_triangle_watertight(WatertightRay r, vec3 v0, vec3 v1, vec3 v2, float tmin, float tmax,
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

// Per-ray setup of the slab test. Direction components below FLT_MIN
// (zero, -0, denormals) count as zero: the ray is parallel to that slab.
struct SlabRay {
  vec3 origin;
  vec3 inv_dir;     // 1 / dir where not parallel (finite), else 0
  bvec3 parallel;   // dir component counted as zero
};

const float FLT_MIN_NORMAL = 1.17549435e-38;

SlabRay make_slab_ray(vec3 origin, vec3 dir) {
  SlabRay r;
  r.origin = origin;
  r.parallel = lessThan(abs(dir), vec3(FLT_MIN_NORMAL));
  r.inv_dir = mix(1.0 / dir, vec3(0.0), r.parallel);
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

bool intersect_box(SlabRay r, vec3 lo, vec3 hi, float tmin, float tmax, out float tnear) {
  vec3 t0 = (lo - r.origin) * r.inv_dir;
  vec3 t1 = (hi - r.origin) * r.inv_dir;
  bvec3 inside = bvec3(uvec3(greaterThanEqual(r.origin, lo)) & uvec3(lessThanEqual(r.origin, hi)));
  vec3 tn = mix(min(t0, t1), mix(vec3(INF), vec3(-INF), inside), r.parallel);
  vec3 tf = mix(max(t0, t1), mix(vec3(-INF), vec3(INF), inside), r.parallel);
  tnear = max(max(tn.x, tn.y), max(tn.z, tmin));
  float tfar = min(min(tf.x, tf.y), min(tf.z, tmax));
  tfar *= tfar >= 0.0 ? ROBUST_FAR_SCALE : ROBUST_FAR_SCALE_NEGATIVE;  // outwards (tmin may be negative)
  return tnear <= tfar;  // flat boxes give tnear == tfar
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

// The box test of a ray whose parallel components are known: `has_parallel`
// is any(r.parallel), decided once per ray, so a subgroup of oblique rays
// takes the short test.
bool intersect_box(SlabRay r, bool has_parallel, vec3 lo, vec3 hi, float tmin, float tmax, out float tnear) {
  if (has_parallel) return intersect_box(r, lo, hi, tmin, tmax, tnear);
  return intersect_box_oblique(r, lo, hi, tmin, tmax, tnear);
}

#endif
