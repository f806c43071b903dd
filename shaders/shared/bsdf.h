// The glTF 2.0 metallic-roughness BRDF (glTF 2.0 specification, Appendix B
// "BRDF Implementation") with importance sampling, shared by the render
// shaders and the CPU mirror so that both scatter the same way.
//
// Conventions
//   Directions are unit vectors in a local shading frame (make_frame): z is
//   the shading normal, which the caller turns to the side of wo. wo points
//   from the hit towards the viewer (Appendix B's V), wi towards the light
//   (L). Either direction with z <= 0 reflects nothing.
//   bsdf_eval returns f(wo, wi) * cos(theta_i) = f * wi.z, the integrand of
//   the reflection integral; a path's throughput is multiplied by
//   bsdf_eval / pdf, which bsdf_sample returns as its weight.
//   Pdfs are per unit solid angle of wi.
//
// The BRDF, exactly as Appendix B (with h = normalize(wo + wi), VdotH = wo.h):
//   D        = a2 / (pi ((n.h)^2 (a2 - 1) + 1)^2)       Trowbridge-Reitz / GGX
//   V        = 1 / (2 (|n.wo| L(wi) + |n.wi| L(wo)))     height-correlated Smith
//              with L(w) = sqrt(a2 + (1 - a2) (n.w)^2)   (V = G / (4 |n.wo| |n.wi|))
//   specular = V D,  diffuse = base / pi                 (Lambert)
//   w        = (1 - VdotH)^5                             Schlick's weight
//   dielectric = mix(diffuse, specular, 0.04 + 0.96 w)   fresnel_mix(ior 1.5)
//   metal      = specular (base + (1 - base) w)          conductor_fresnel
//   f          = mix(dielectric, metal, metallic)
// with alpha = roughness^2 (roughness is glTF's perceptual roughness) and
// a2 = alpha^2. Appendix B warns that the fresnel_mix coupling is not
// energy-conserving: for a white dielectric the directional albedo rises
// above 1 at grazing view angles (tests/test_bsdf.cpp gives the measured
// values). Single scattering GGX also loses the light that would bounce
// between microfacets more than once, so a white rough metal reflects less
// than 1.
//
// Sampling: one-sample multiple importance sampling of two lobes. With
// probability p_spec (bsdf_specular_probability) a visible GGX normal is
// drawn (Heitz 2018) and wo reflected about it, else a cosine-distributed
// direction (the diffuse lobe). The pdf of the result is the mixture
//   pdf = p_spec * pdf_spec + (1 - p_spec) * pdf_diffuse,
// the balance heuristic over both lobes, so eval / pdf is unbiased and
// bounded wherever either lobe is large.
#ifndef VKRT_BSDF_H
#define VKRT_BSDF_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(float, BSDF_PI, 3.14159265358979324f);
VKRT_CONST(float, BSDF_INV_PI, 0.318309886183790672f);

// The smallest alpha (= roughness^2). At alpha = 0 the GGX D is a delta
// (0/0 at h = n, and the VNDF pdf is infinite), so roughness 0 is clamped to
// alpha = 1e-3: D <= 1 / (pi alpha^2) ~ 3.2e5 and every pdf stays finite,
// while the lobe (about alpha radians wide) is still ~1e4 times wider than
// the float resolution of a unit direction (~6e-8), so the direction a
// sample reflects to gives back the half vector it was drawn with, and
// eval / pdf keeps its exact cancellation. Visually a mirror.
VKRT_CONST(float, BSDF_ALPHA_MIN, 1.0e-3f);
// glTF's dielectric: ior 1.5, f0 = ((1 - ior) / (1 + ior))^2 = 0.04.
VKRT_CONST(float, BSDF_DIELECTRIC_F0, 0.04f);
// Bounds on the probability of the specular lobe when both lobes are
// present, so that neither is starved where the estimate is poor.
VKRT_CONST(float, BSDF_LOBE_PROB_MIN, 0.1f);
VKRT_CONST(float, BSDF_LOBE_PROB_MAX, 0.9f);

VKRT_CONST(uint, BSDF_LOBE_NONE, 0u);
VKRT_CONST(uint, BSDF_LOBE_DIFFUSE, 1u);
VKRT_CONST(uint, BSDF_LOBE_SPECULAR, 2u);

// The material at a hit as the BSDF sees it (textures and factors already
// applied). Not a buffer layout: a value passed between functions.
struct BsdfInput {
  vec3 base_color;  // linear RGB: the diffuse colour of a dielectric, f0 of a metal
  float metallic;   // [0, 1]
  float roughness;  // glTF's perceptual roughness in [0, 1]; alpha = roughness^2
};

struct BsdfSample {
  vec3 wi;       // the sampled direction, local frame
  float pdf;     // the mixture pdf of wi (bsdf_pdf); 0: no sample
  vec3 weight;   // bsdf_eval(wo, wi) / pdf; 0 if wi left below the surface
  uint lobe;     // BSDF_LOBE_*: which lobe drew wi
};

// --- Shading frame ----------------------------------------------------------
// An orthonormal, right-handed basis (t, b, n) around the unit normal n:
// Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017,
// the same basis as cosine_direction in shading.h.
struct ShadingFrame {
  vec3 t;
  vec3 b;
  vec3 n;
};

VKRT_FN ShadingFrame make_frame(vec3 n) {
  float sign_z = n.z >= 0.0f ? 1.0f : -1.0f;
  float a = -1.0f / (sign_z + n.z);
  float b = n.x * n.y * a;
  ShadingFrame f;
  f.t = vec3(1.0f + sign_z * n.x * n.x * a, sign_z * b, -sign_z * n.x);
  f.b = vec3(b, sign_z + n.y * n.y * a, -n.y);
  f.n = n;
  return f;
}

VKRT_FN vec3 to_local(ShadingFrame f, vec3 v) { return vec3(dot(v, f.t), dot(v, f.b), dot(v, f.n)); }

VKRT_FN vec3 to_world(ShadingFrame f, vec3 v) { return v.x * f.t + v.y * f.b + v.z * f.n; }

// --- The terms of Appendix B --------------------------------------------------
VKRT_FN float bsdf_alpha(float roughness) { return max(roughness * roughness, BSDF_ALPHA_MIN); }

// Schlick's weight (1 - c)^5 for the Fresnel term f0 + (1 - f0) w.
VKRT_FN float schlick_weight(float cos_theta) {
  float m = clamp(1.0f - cos_theta, 0.0f, 1.0f);
  float m2 = m * m;
  return m2 * m2 * m;
}

// GGX D for a unit half vector h, a2 = alpha^2. (n.h)^2 (a2 - 1) + 1 is
// written as h.x^2 + h.y^2 + a2 h.z^2 (equal for a unit h), which does not
// cancel near h = n where D peaks.
VKRT_FN float ggx_d(vec3 h, float a2) {
  if (!(h.z > 0.0f)) return 0.0f;
  float k = h.x * h.x + h.y * h.y + a2 * h.z * h.z;
  return a2 / (BSDF_PI * k * k);
}

// sqrt(a2 + (1 - a2) (n.w)^2) for a unit w, written without cancellation.
VKRT_FN float ggx_lambda_length(vec3 w, float a2) { return sqrt(a2 * (w.x * w.x + w.y * w.y) + w.z * w.z); }

// The height-correlated Smith visibility V = G2 / (4 |n.wo| |n.wi|) for
// wo.z, wi.z > 0. The denominator is bounded below so V stays finite when
// both directions graze the horizon (it is then multiplied by wi.z ~ 0).
VKRT_FN float ggx_smith_v(vec3 wo, vec3 wi, float a2) {
  float den = wo.z * ggx_lambda_length(wi, a2) + wi.z * ggx_lambda_length(wo, a2);
  return 0.5f / max(den, 1.0e-30f);
}

// Unit h = normalize(wo + wi), or (0, 0, 0) when wo and wi are (nearly)
// opposite and h is undefined.
VKRT_FN vec3 bsdf_half_vector(vec3 wo, vec3 wi) {
  vec3 h = wo + wi;
  float hh = dot(h, h);
  return hh > 1.0e-30f ? h * inversesqrt(hh) : vec3(0.0f);
}

// f(wo, wi) * wi.z (see the top of this file).
VKRT_FN vec3 bsdf_eval(BsdfInput m, vec3 wo, vec3 wi) {
  if (!(wo.z > 0.0f) || !(wi.z > 0.0f)) return vec3(0.0f);
  vec3 h = bsdf_half_vector(wo, wi);
  if (!(h.z > 0.0f)) return vec3(0.0f);
  float alpha = bsdf_alpha(m.roughness);
  float a2 = alpha * alpha;
  float w = schlick_weight(dot(wo, h));
  float specular = ggx_d(h, a2) * ggx_smith_v(wo, wi, a2);
  vec3 diffuse = m.base_color * BSDF_INV_PI;
  vec3 dielectric = mix(diffuse, vec3(specular), BSDF_DIELECTRIC_F0 + (1.0f - BSDF_DIELECTRIC_F0) * w);
  vec3 metal = specular * (m.base_color + (vec3(1.0f) - m.base_color) * w);
  return mix(dielectric, metal, clamp(m.metallic, 0.0f, 1.0f)) * wi.z;
}

// --- Sampling -----------------------------------------------------------------
// The probability of drawing from the specular lobe: an estimate of the
// Fresnel-weighted albedo of each lobe with the Fresnel term taken at n.wo
// (where the mirror direction has VdotH = n.wo) and the GGX albedo taken as 1:
//   F_d = 0.04 + 0.96 (1 - n.wo)^5,  F_m = Y + (1 - Y) (1 - n.wo)^5,
//   S = mix(F_d, F_m, metallic),     K = (1 - metallic) (1 - F_d) Y,
//   p_spec = clamp(S / (S + K), 0.1, 0.9)   if K > 0, else 1,
// Y the Rec. 709 luminance of the base colour. It depends on wo only, so the
// mixture pdf below is that of the sampler.
VKRT_FN float bsdf_specular_probability(BsdfInput m, vec3 wo) {
  float w = schlick_weight(wo.z);
  float y = max(dot(m.base_color, vec3(0.2126f, 0.7152f, 0.0722f)), 0.0f);
  float metallic = clamp(m.metallic, 0.0f, 1.0f);
  float f_d = BSDF_DIELECTRIC_F0 + (1.0f - BSDF_DIELECTRIC_F0) * w;
  float f_m = y + (1.0f - y) * w;
  float s = mix(f_d, f_m, metallic);
  float k = (1.0f - metallic) * (1.0f - f_d) * y;
  if (!(k > 0.0f)) return 1.0f;
  return clamp(s / (s + k), BSDF_LOBE_PROB_MIN, BSDF_LOBE_PROB_MAX);
}

// A visible normal of the GGX distribution seen from wo (wo.z > 0), from u in
// [0,1)^2: Heitz, "Sampling the GGX Distribution of Visible Normals", JCGT
// 7(4), 2018. Stretch wo to the alpha = 1 configuration (a hemisphere), draw
// a point uniformly on the hemisphere's projected area seen from there (a
// disk whose far half is squeezed by (1 + v.z) / 2), lift it onto the
// hemisphere, and unstretch the normal.
VKRT_FN vec3 sample_ggx_vndf(vec3 wo, float alpha, vec2 u) {
  vec3 v = normalize(vec3(alpha * wo.x, alpha * wo.y, wo.z));
  float len2 = v.x * v.x + v.y * v.y;
  vec3 t1 = len2 > 1.0e-20f ? vec3(-v.y, v.x, 0.0f) * inversesqrt(len2) : vec3(1.0f, 0.0f, 0.0f);
  vec3 t2 = cross(v, t1);
  float r = sqrt(u.x);
  float phi = 2.0f * BSDF_PI * u.y;
  float p1 = r * cos(phi);
  float p2 = r * sin(phi);
  float squeeze = 0.5f * (1.0f + v.z);
  p2 = mix(sqrt(max(1.0f - p1 * p1, 0.0f)), p2, squeeze);
  vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(1.0f - p1 * p1 - p2 * p2, 0.0f)) * v;
  return normalize(vec3(alpha * nh.x, alpha * nh.y, max(nh.z, 0.0f)));
}

// The density of wi = reflect(-wo, h) for h drawn by sample_ggx_vndf, on the
// whole sphere of wi (a reflection may leave below the surface):
// D_wo(h) / (4 wo.h) (Walter et al., "Microfacet Models for Refraction
// through Rough Surfaces", EGSR 2007, eq. 14) with the visible-normal density
// D_wo(h) = G1(wo) wo.h D(h) / wo.z (Heitz 2018, eq. 1) and
// G1(wo) / wo.z = 2 / (wo.z + L(wo)), which stays finite at grazing wo.
VKRT_FN float ggx_reflection_pdf(vec3 wo, vec3 wi, float a2) {
  if (!(wo.z > 0.0f)) return 0.0f;
  vec3 h = bsdf_half_vector(wo, wi);
  if (!(dot(wo, h) > 0.0f)) return 0.0f;
  return ggx_d(h, a2) * 0.5f / (wo.z + ggx_lambda_length(wo, a2));
}

// A cosine-distributed direction about z (Malley's method, as
// cosine_direction in shading.h), pdf wi.z / pi.
VKRT_FN vec3 sample_cosine_local(vec2 u) {
  float r = sqrt(u.x);
  float phi = 2.0f * BSDF_PI * u.y;
  return vec3(r * cos(phi), r * sin(phi), sqrt(max(1.0f - u.x, 0.0f)));
}

// The pdf of bsdf_sample drawing wi: the mixture of both lobes. Defined on
// the whole sphere (it integrates to 1 there): below the surface only the
// specular lobe has density.
VKRT_FN float bsdf_pdf(BsdfInput m, vec3 wo, vec3 wi) {
  if (!(wo.z > 0.0f)) return 0.0f;
  float p_spec = bsdf_specular_probability(m, wo);
  float alpha = bsdf_alpha(m.roughness);
  float pdf_spec = ggx_reflection_pdf(wo, wi, alpha * alpha);
  float pdf_diffuse = wi.z > 0.0f ? wi.z * BSDF_INV_PI : 0.0f;
  return p_spec * pdf_spec + (1.0f - p_spec) * pdf_diffuse;
}

// One direction from u in [0,1)^2 and u_lobe in [0,1) (which lobe). A
// direction that leaves below the surface comes back with its pdf (> 0) and
// weight 0: the path ends there. wo.z <= 0 gives pdf 0 and weight 0.
VKRT_FN BsdfSample bsdf_sample(BsdfInput m, vec3 wo, vec2 u, float u_lobe) {
  BsdfSample s;
  s.wi = vec3(0.0f, 0.0f, 1.0f);
  s.pdf = 0.0f;
  s.weight = vec3(0.0f);
  s.lobe = BSDF_LOBE_NONE;
  if (!(wo.z > 0.0f)) return s;
  if (u_lobe < bsdf_specular_probability(m, wo)) {
    vec3 h = sample_ggx_vndf(wo, bsdf_alpha(m.roughness), u);
    s.wi = normalize(reflect(-wo, h));
    s.lobe = BSDF_LOBE_SPECULAR;
  } else {
    s.wi = sample_cosine_local(u);
    s.lobe = BSDF_LOBE_DIFFUSE;
  }
  s.pdf = bsdf_pdf(m, wo, s.wi);
  if (s.pdf > 0.0f) s.weight = bsdf_eval(m, wo, s.wi) / s.pdf;
  return s;
}

// --- Multiple importance sampling ----------------------------------------------
// Veach's power heuristic with beta = 2: the weight of a sample drawn by
// strategy a with pdf pdf_a when strategy b would have drawn it with pdf_b,
// pdf_a^2 / (pdf_a^2 + pdf_b^2). Written with the ratio of the smaller pdf to
// the larger so that squares cannot overflow; an infinite pdf (a delta
// lobe or a point light) takes all the weight (1/2 each when both are
// infinite); 0 when pdf_a is 0 or NaN, 1 when pdf_b is 0 or NaN and pdf_a > 0.
// power_heuristic(a, b) + power_heuristic(b, a) = 1 whenever a or b is > 0.
VKRT_FN float power_heuristic(float pdf_a, float pdf_b) {
  if (!(pdf_a > 0.0f)) return 0.0f;
  if (!(pdf_b > 0.0f)) return 1.0f;
  bool inf_a = isinf(pdf_a);
  bool inf_b = isinf(pdf_b);
  if (inf_a || inf_b) return inf_a ? (inf_b ? 0.5f : 1.0f) : 0.0f;
  if (pdf_a >= pdf_b) {
    float r = pdf_b / pdf_a;
    return 1.0f / (1.0f + r * r);
  }
  float r = pdf_a / pdf_b;
  float r2 = r * r;
  return r2 / (1.0f + r2);
}

VKRT_NAMESPACE_END
#endif
