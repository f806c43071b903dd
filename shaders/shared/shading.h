// Shading pieces shared by the shading kernel (wf_shade.comp) and the CPU reference renderer, so
// both compute the same colour from the same hit.
//
// A hit's colour: base * (ambient * ao + (1 - ambient) * max(ns . l, 0) * lit)
//   base     the material's base colour factor times its base colour texture
//            (bilinear, in linear space, glTF wrap modes) where it has one;
//   ns       the interpolated vertex normal where the mesh has normals, else
//            the geometric normal, turned to face the incoming ray;
//   lit      1 if a shadow ray towards the light escapes, else 0 (no shadow
//            ray when the light is behind the geometric surface: lit = 0);
//   ao       the share of `ao` cosine-distributed rays that travel
//            ao_distance unblocked (1 without --ao).
// Secondary rays start at the hit point rebuilt from its barycentrics and
// offset along the geometric normal (offset_ray).
#ifndef VKRT_SHADING_H
#define VKRT_SHADING_H
#include "glsl_cpp.h"
#include "sampling.h"
VKRT_NAMESPACE_BEGIN

// Wächter & Binder, "A Fast and Robust Method for Avoiding Self-
// Intersection", Ray Tracing Gems (2019), ch. 6: move p along n by a few
// ulps (integer offset of the float bits), or by a small absolute amount
// close to the origin where ulps are tiny.
VKRT_CONST(float, OFFSET_ORIGIN, 1.0f / 32.0f);
VKRT_CONST(float, OFFSET_FLOAT_SCALE, 1.0f / 65536.0f);
VKRT_CONST(float, OFFSET_INT_SCALE, 256.0f);

VKRT_FN float offset_component(float p, float n) {
  int of = int(OFFSET_INT_SCALE * n);
  float p_i = intBitsToFloat(floatBitsToInt(p) + (p < 0.0f ? -of : of));
  return abs(p) < OFFSET_ORIGIN ? p + OFFSET_FLOAT_SCALE * n : p_i;
}

// p moved off the surface to the side n (unit geometric normal) points to.
VKRT_FN vec3 offset_ray(vec3 p, vec3 n) {
  return vec3(offset_component(p.x, n.x), offset_component(p.y, n.y), offset_component(p.z, n.z));
}

// The hit point from its barycentrics (u of v1, v of v2), as Wächter & Binder
// recommend instead of origin + t * direction.
VKRT_FN vec3 hit_point(vec3 v0, vec3 v1, vec3 v2, float u, float v) { return v0 + u * (v1 - v0) + v * (v2 - v0); }

// Unit geometric normal turned against `dir`; a zero-area triangle (never hit
// by the watertight test) would give -dir.
VKRT_FN vec3 facing_geometric_normal(vec3 v0, vec3 v1, vec3 v2, vec3 dir) {
  vec3 n = cross(v1 - v0, v2 - v0);
  float len = length(n);
  n = len > 0.0f ? n / len : -dir / length(dir);
  return dot(n, dir) > 0.0f ? -n : n;
}

// Texture coordinates at barycentrics (u of vertex 1, v of vertex 2).
VKRT_FN vec2 interpolate_uv(vec2 uv0, vec2 uv1, vec2 uv2, float u, float v) {
  return (1.0f - u - v) * uv0 + u * uv1 + v * uv2;
}

// The interpolated vertex normal on the side of the facing geometric normal ng.
VKRT_FN vec3 facing_shading_normal(vec3 n0, vec3 n1, vec3 n2, float u, float v, vec3 ng) {
  vec3 n = (1.0f - u - v) * n0 + u * n1 + v * n2;
  float len = length(n);
  if (!(len > 0.0f)) return ng;
  n = n / len;
  return dot(n, ng) < 0.0f ? -n : n;
}

// A cosine-distributed direction around the unit normal n from u in [0,1)^2
// (Malley's method; orthonormal basis of Duff et al., JCGT 6(1), 2017).
VKRT_FN vec3 cosine_direction(vec3 n, vec2 u) {
  float sign_z = n.z >= 0.0f ? 1.0f : -1.0f;
  float a = -1.0f / (sign_z + n.z);
  float b = n.x * n.y * a;
  vec3 t = vec3(1.0f + sign_z * n.x * n.x * a, sign_z * b, -sign_z * n.x);
  vec3 s = vec3(b, sign_z + n.y * n.y * a, -n.y);
  float r = sqrt(u.x);
  float phi = 6.2831853071795864f * u.y;
  return normalize(r * cos(phi) * t + r * sin(phi) * s + sqrt(max(1.0f - u.x, 0.0f)) * n);
}

VKRT_FN vec3 shade_colour(vec3 base, float ambient, float ao, float n_dot_l, float lit) {
  return base * (ambient * ao + (1.0f - ambient) * max(n_dot_l, 0.0f) * lit);
}

// The colour of a primitive in the primitive view: its id hashed (the
// integer hash of sampling.h) into
// [0.1, 0.9] per channel, so that neighbours differ and none is black.
VKRT_FN vec3 primitive_colour(uint prim) {
  uint h = hash_u32(prim * 0x9E3779B9u + 0x632BE5ABu);
  return vec3(float(h & 255u), float((h >> 8u) & 255u), float((h >> 16u) & 255u)) / 255.0f * 0.8f + 0.1f;
}

// --- Textures ----------------------------------------------------------------
// Texels of every texture and every mip level, one packed RGBA8 uint each,
// in one buffer: level l of a texture follows level l - 1, with size
// max(1, width >> l) x max(1, height >> l). Levels are made on the host
// (render/shading_data.hpp: 2x2 box filter, sRGB textures averaged in
// linear space). GpuTexture gives each texture's first texel, size, glTF
// wrap modes, level count and flags.
VKRT_CONST(uint, WRAP_REPEAT, 10497u);
VKRT_CONST(uint, WRAP_CLAMP_TO_EDGE, 33071u);
VKRT_CONST(uint, WRAP_MIRRORED_REPEAT, 33648u);
VKRT_CONST(uint, TEXTURE_SRGB, 1u);     // flags: decode texels from sRGB (base colour, emissive)
VKRT_CONST(uint, TEXTURE_NEAREST, 2u);  // flags: nearest texel and level (glTF NEAREST filters)

struct GpuTexture {
  uint first_texel;
  uint width;
  uint height;
  uint wrap;    // wrap_s | wrap_t << 16
  uint levels;  // mip levels, >= 1
  uint flags;   // TEXTURE_*
  uint pad0;
  uint pad1;
};

VKRT_FN uint mip_width(GpuTexture t, uint level) { return max(t.width >> level, 1u); }
VKRT_FN uint mip_height(GpuTexture t, uint level) { return max(t.height >> level, 1u); }

// The record of one level: its first texel and size (levels 1, wrap kept).
VKRT_FN GpuTexture mip_level(GpuTexture t, uint level) {
  GpuTexture l = t;
  for (uint k = 0u; k < level; ++k) l.first_texel += mip_width(t, k) * mip_height(t, k);
  l.width = mip_width(t, level);
  l.height = mip_height(t, level);
  l.levels = 1u;
  return l;
}

VKRT_FN float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : pow((c + 0.055f) / 1.055f, 2.4f);
}

VKRT_FN vec4 unpack_unorm8(uint packed) {
  return vec4(float(packed & 255u), float((packed >> 8u) & 255u), float((packed >> 16u) & 255u),
              float(packed >> 24u)) / 255.0f;
}

VKRT_FN vec4 unpack_srgb8(uint packed) {
  vec4 c = unpack_unorm8(packed);
  return vec4(srgb_to_linear(c.x), srgb_to_linear(c.y), srgb_to_linear(c.z), c.w);
}

// A texel of a texture with these flags: sRGB-decoded or as stored.
VKRT_FN vec4 unpack_texel(uint flags, uint packed) {
  return (flags & TEXTURE_SRGB) != 0u ? unpack_srgb8(packed) : unpack_unorm8(packed);
}

// Texel coordinate i (may be outside [0, n)) wrapped by the glTF mode.
VKRT_FN uint wrap_texel(int i, uint n, uint mode) {
  int size = int(n);
  if (mode == WRAP_CLAMP_TO_EDGE) return uint(clamp(i, 0, size - 1));
  if (mode == WRAP_MIRRORED_REPEAT) {
    int period = 2 * size;
    int m = ((i % period) + period) % period;
    return uint(m < size ? m : period - 1 - m);
  }
  return uint(((i % size) + size) % size);
}

// The four texels of bilinear filtering at uv, and the weights of the
// second column / row (glTF: uv (0,0) is the first texel of the top row).
struct TextureTaps {
  uvec4 texels;  // (x0,y0), (x1,y0), (x0,y1), (x1,y1): indices into the texel buffer
  vec2 frac;
};

VKRT_FN TextureTaps texture_taps(GpuTexture tex, vec2 uv) {
  if (any(isnan(uv))) uv = vec2(0.0f);
  vec2 p = uv * vec2(float(tex.width), float(tex.height)) - 0.5f;
  vec2 f = floor(p);
  // Far outside [0,1] float texel coordinates lose their fraction; clamp
  // to a range where int conversion is defined.
  f = clamp(f, vec2(-1.0e7f), vec2(1.0e7f));
  int x = int(f.x), y = int(f.y);
  uint ws = tex.wrap & 0xffffu, wt = tex.wrap >> 16u;
  uint x0 = wrap_texel(x, tex.width, ws), x1 = wrap_texel(x + 1, tex.width, ws);
  uint y0 = wrap_texel(y, tex.height, wt), y1 = wrap_texel(y + 1, tex.height, wt);
  TextureTaps taps;
  taps.texels = tex.first_texel + uvec4(y0 * tex.width + x0, y0 * tex.width + x1, y1 * tex.width + x0,
                                        y1 * tex.width + x1);
  taps.frac = clamp(p - f, vec2(0.0f), vec2(1.0f));
  return taps;
}

VKRT_FN vec4 blend_taps(vec4 t00, vec4 t10, vec4 t01, vec4 t11, vec2 f) {
  return mix(mix(t00, t10, f.x), mix(t01, t11, f.x), f.y);
}

// Trilinear filtering at a fractional level: the taps of the two levels
// around it and the weight of the upper one; with TEXTURE_NEAREST (or a
// single level) both levels are the nearest one, and the taps' fractions
// are rounded (nearest texel).
struct TrilinearTaps {
  TextureTaps a;  // level floor(lod)
  TextureTaps b;  // the next level
  float t;        // weight of b
};

VKRT_FN TrilinearTaps trilinear_taps(GpuTexture tex, vec2 uv, float lod) {
  TrilinearTaps taps;
  float l = clamp(lod, 0.0f, float(tex.levels - 1u));
  bool nearest = (tex.flags & TEXTURE_NEAREST) != 0u;
  uint l0 = nearest ? uint(l + 0.5f) : uint(l);
  uint l1 = min(l0 + 1u, tex.levels - 1u);
  taps.a = texture_taps(mip_level(tex, l0), uv);
  taps.b = texture_taps(mip_level(tex, nearest ? l0 : l1), uv);
  taps.t = nearest ? 0.0f : l - float(l0);
  if (nearest) {
    taps.a.frac = floor(taps.a.frac + 0.5f);
    taps.b.frac = taps.a.frac;
  }
  return taps;
}

VKRT_NAMESPACE_END
#endif
