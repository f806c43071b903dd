// Environment maps: an equirectangular image of the radiance arriving from
// every direction, its mapping between directions and texture coordinates,
// and importance sampling proportional to luminance per solid angle. Shared
// by the shaders and the CPU renderer; host/render/environment.cpp builds
// the tables.
//
// Mapping (+Y up as in glTF; longitude along x, polar angle along y):
//   theta = atan2(length(dir.xz), dir.y)  in [0, pi]    0: +Y, the top row
//   phi   = atan2(dir.x, -dir.z)          in [-pi, pi]  0: -Z, the image centre
//   u = 0.5 + phi / (2 pi),   v = theta / pi
//   inverse: dir = (sin theta sin phi, cos theta, -sin theta cos phi)
// The centre of the image is -Z (where a default glTF camera looks), u = 0.75
// is +X, u = 0.25 is -X, u = 0 and u = 1 are +Z (the seam); v = 0 is +Y and
// v = 1 is -Y. Seen from inside, the image is not mirrored: looking at -Z
// with +Y up, +X (larger u) is on the right. Directions need not be unit
// length; on the Y axis (no longitude) u = 0.5.
//
// Texel (i, j) (row-major, top row first, W x H) covers u in [i/W, (i+1)/W)
// and v in [j/H, (j+1)/H). Radiance lookups are nearest (the texel holding
// uv, no filtering), so the radiance is piecewise constant per texel, as the
// sampling density is.
//
// Sampling: texel (i, j) is drawn with probability P_ij proportional to
// luminance_ij * Omega_j, where Omega_j = (2 pi / W)(cos theta_j - cos
// theta_(j+1)) is its solid angle: first a row from the marginal CDF, then a
// column from that row's conditional CDF. Inside the texel the direction is
// uniform in phi and in cos theta, so the density is constant per texel:
//   pdf_sa = P_ij / Omega_j.
// This is pdf_uv / (2 pi^2 sin theta) (env_pdf_uv_to_solid_angle) for the
// density in uv, which inside a texel carries the factor sin theta that the
// Jacobian divides out: nothing diverges at the poles, and a constant map has
// pdf 1 / (4 pi) everywhere.
//
// Tables (flat float arrays, std430, stride 4):
//   marginal     H + 1 values from 0 to 1: row j has probability
//                marginal[j + 1] - marginal[j]
//   conditional  H * (W + 1) values: row j's CDF over its columns at
//                j * (W + 1), from 0 to 1
//   texels       W * H vec4 (RGB radiance, alpha unused), read by the caller
// A map that is black everywhere is sampled by solid angle (uniformly over
// the sphere) and has power 0: an integrator can skip it.
//
// The table reads: GLSL files define VKRT_ENV_MARGINAL(i) and
// VKRT_ENV_CONDITIONAL(i) (buffer reads) before including this header, which
// then also declares env_cdf, env_cdf_search, env_sample and env_pdf; without
// them only the mapping is declared. In C++ those functions take the tables
// as a first argument, EnvTables (pointers to the host's vectors).
#ifndef VKRT_ENVIRONMENT_H
#define VKRT_ENVIRONMENT_H
#include "glsl_cpp.h"
#include "sampling.h"
VKRT_NAMESPACE_BEGIN

struct GpuEnvironment {  // std430 / push constants, 16 bytes
  uint width;
  uint height;
  float power;  // integral of luminance over the sphere (sum of luminance * Omega); 0: black
  uint reserved;
};

VKRT_CONST(float, ENV_PI, 3.14159265358979324f);

VKRT_FN vec2 env_dir_to_uv(vec3 dir) {
  float rho = length(vec2(dir.x, dir.z));
  float phi = rho > 0.0f ? atan(dir.x, -dir.z) : 0.0f;
  float theta = atan(rho, dir.y);
  return vec2(0.5f + phi * (0.5f / ENV_PI), theta * (1.0f / ENV_PI));
}

VKRT_FN vec3 env_uv_to_dir(vec2 uv) {
  float phi = (uv.x - 0.5f) * (2.0f * ENV_PI);
  float theta = uv.y * ENV_PI;
  float s = sin(theta);
  return vec3(s * sin(phi), cos(theta), -s * cos(phi));
}

// The texel (i, j) holding uv; uv outside [0, 1] is clamped (u = 1 is the
// seam, as u = 0), NaN gives the centre.
VKRT_FN uvec2 env_texel_of_uv(GpuEnvironment env, vec2 uv) {
  if (any(isnan(uv))) uv = vec2(0.5f);
  uv = clamp(uv, vec2(0.0f), vec2(1.0f));
  uint i = min(uint(uv.x * float(env.width)), env.width - 1u);
  uint j = min(uint(uv.y * float(env.height)), env.height - 1u);
  return uvec2(i, j);
}

// Index into the texels of the texel seen in direction dir (nearest lookup).
VKRT_FN uint env_texel_index(GpuEnvironment env, vec3 dir) {
  uvec2 t = env_texel_of_uv(env, env_dir_to_uv(dir));
  return t.y * env.width + t.x;
}

// The solid angle of a texel of row j, (2 pi / W)(cos(pi j / H) -
// cos(pi (j + 1) / H)), written as a product of sines so that it stays
// accurate at the poles.
VKRT_FN float env_texel_solid_angle(GpuEnvironment env, uint j) {
  float h = ENV_PI / float(env.height);
  return (4.0f * ENV_PI / float(env.width)) * sin((float(j) + 0.5f) * h) * sin(0.5f * h);
}

// cos theta and sin theta at t in [0, 1] across row j (t = 0: its top edge),
// uniform in cos theta. z = 1 - cos theta runs from 2 sin^2(a / 2) over the
// span cos a - cos(a + h); rows below the equator are mirrored to the north
// so that z, and sin theta = sqrt(z (2 - z)), stay accurate at both poles.
VKRT_FN vec2 env_row_cos_sin(uint j, uint height, float t) {
  bool south = 2u * j + 1u > height;
  uint k = south ? height - 1u - j : j;
  float tk = south ? 1.0f - t : t;
  float h = ENV_PI / float(height);
  float a = float(k) * h;
  float sa = sin(0.5f * a);
  float z = 2.0f * sa * sa + tk * (2.0f * sin(a + 0.5f * h) * sin(0.5f * h));
  float cos_theta = 1.0f - z;
  float sin_theta = sqrt(max(z * (2.0f - z), 0.0f));
  return vec2(south ? -cos_theta : cos_theta, sin_theta);
}

// A density over the unit square in uv as a density over solid angle
// (d omega = 2 pi^2 sin theta du dv); 0 where sin theta is not positive (the
// poles), where no finite uv density gives a finite one.
VKRT_FN float env_pdf_uv_to_solid_angle(float pdf_uv, float sin_theta) {
  return sin_theta > 0.0f ? pdf_uv / (2.0f * ENV_PI * ENV_PI * sin_theta) : 0.0f;
}

struct EnvSample {
  vec3 dir;    // unit
  float pdf;   // per solid angle, > 0
  uint texel;  // j * W + i: its radiance is texels[texel]
};

VKRT_NAMESPACE_END
#endif  // VKRT_ENVIRONMENT_H

// The sampling functions have a guard of their own: a shader that includes
// this header first without the table reads (through render_push.h, for
// GpuEnvironment) includes it again once its buffers and VKRT_ENV_* exist.
#if (defined(__cplusplus) || defined(VKRT_ENV_MARGINAL)) && !defined(VKRT_ENVIRONMENT_SAMPLING_H)
#define VKRT_ENVIRONMENT_SAMPLING_H
VKRT_NAMESPACE_BEGIN
#ifdef __cplusplus
struct EnvTables {
  const float* marginal;
  const float* conditional;
};
#define VKRT_ENV_TABLES EnvTables env_tables,
#define VKRT_ENV_TABLES_ARG env_tables,
#define VKRT_ENV_MARGINAL(i) env_tables.marginal[i]
#define VKRT_ENV_CONDITIONAL(i) env_tables.conditional[i]
#else
#define VKRT_ENV_TABLES
#define VKRT_ENV_TABLES_ARG
#endif

// Value i of the marginal CDF (table 0) or of the conditional CDFs (table 1).
VKRT_FN float env_cdf(VKRT_ENV_TABLES uint table, uint i) {
  return table == 0u ? VKRT_ENV_MARGINAL(i) : VKRT_ENV_CONDITIONAL(i);
}

// The interval k in [0, n) with cdf[first + k] <= u < cdf[first + k + 1], by
// binary search, for u in [0, 1) and a CDF with cdf[first] = 0 and
// cdf[first + n] = 1; the interval found never has zero width.
VKRT_FN uint env_cdf_search(VKRT_ENV_TABLES uint table, uint first, uint n, float u) {
  uint lo = 0u, hi = n;
  while (hi - lo > 1u) {
    uint mid = (lo + hi) / 2u;
    if (env_cdf(VKRT_ENV_TABLES_ARG table, first + mid) <= u)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

// A direction drawn from u in [0,1)^2 (u.y picks the row, u.x the column;
// where each falls inside its interval places the direction in the texel).
VKRT_FN EnvSample env_sample(VKRT_ENV_TABLES GpuEnvironment env, vec2 u) {
  u = clamp(u, vec2(0.0f), vec2(ONE_MINUS_EPSILON));
  uint w = env.width;
  uint j = env_cdf_search(VKRT_ENV_TABLES_ARG 0u, 0u, env.height, u.y);
  float m0 = env_cdf(VKRT_ENV_TABLES_ARG 0u, j);
  float m1 = env_cdf(VKRT_ENV_TABLES_ARG 0u, j + 1u);
  uint row = j * (w + 1u);
  uint i = env_cdf_search(VKRT_ENV_TABLES_ARG 1u, row, w, u.x);
  float c0 = env_cdf(VKRT_ENV_TABLES_ARG 1u, row + i);
  float c1 = env_cdf(VKRT_ENV_TABLES_ARG 1u, row + i + 1u);
  float tv = clamp((u.y - m0) / (m1 - m0), 0.0f, 1.0f);
  float tu = clamp((u.x - c0) / (c1 - c0), 0.0f, 1.0f);
  vec2 cs = env_row_cos_sin(j, env.height, tv);
  float phi = ((float(i) + tu) / float(w) - 0.5f) * (2.0f * ENV_PI);
  EnvSample s;
  s.dir = vec3(cs.y * sin(phi), cs.x, -cs.y * cos(phi));
  s.pdf = (m1 - m0) * (c1 - c0) / env_texel_solid_angle(env, j);
  s.texel = j * w + i;
  return s;
}

// The solid-angle density with which env_sample draws dir: P_ij / Omega_j of
// its texel, from the same CDF differences (0 for a texel it never draws).
VKRT_FN float env_pdf(VKRT_ENV_TABLES GpuEnvironment env, vec3 dir) {
  uvec2 t = env_texel_of_uv(env, env_dir_to_uv(dir));
  uint row = t.y * (env.width + 1u);
  float p_row = env_cdf(VKRT_ENV_TABLES_ARG 0u, t.y + 1u) - env_cdf(VKRT_ENV_TABLES_ARG 0u, t.y);
  float p_col = env_cdf(VKRT_ENV_TABLES_ARG 1u, row + t.x + 1u) - env_cdf(VKRT_ENV_TABLES_ARG 1u, row + t.x);
  return p_row * p_col / env_texel_solid_angle(env, t.y);
}

#undef VKRT_ENV_TABLES
#undef VKRT_ENV_TABLES_ARG
#ifdef __cplusplus
#undef VKRT_ENV_MARGINAL
#undef VKRT_ENV_CONDITIONAL
#endif
VKRT_NAMESPACE_END
#endif  // VKRT_ENVIRONMENT_SAMPLING_H
