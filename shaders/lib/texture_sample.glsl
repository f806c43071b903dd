// Texture lookups from the scene's packed texels (shading.h: RGBA8, every
// mip level, the sampler's wraps and filters): trilinear at the ray cone's
// level (shading) and level 0 (the alpha test, emission of light samples).
// Requires, before inclusion, the buffers `textures` (GpuTexture[]) and
// `texels` (uint[]), and HAS_TEXTURES, a bool expression (a specialization
// constant in the shading kernel, a push-constant flag in the trace
// kernels' alpha test). The CPU mirror (render/cpu_surface.cpp) does the
// same in C++ with the same shared functions.
//
// The loop over the two levels stays rolled ([[dont_unroll]]): every
// function is inlined where it is called, and lavapipe compiles each texel
// decode (three pow for sRGB) as a long polynomial, so one level's four
// decodes instead of eight keep the shading kernel's compile short
// (docs/rendering-benchmarks.md); the values are the same. The four taps
// are unrolled: rolled too, their array lives in memory and the shading
// stage of a textured scene takes about a tenth longer, for no measurable
// compile time saved.
#ifndef VKRT_TEXTURE_SAMPLE_GLSL
#define VKRT_TEXTURE_SAMPLE_GLSL
#extension GL_EXT_control_flow_attributes : require

vec4 fetch_texel(GpuTexture tex, uint index) { return unpack_texel(tex.flags, texels[index]); }

vec4 fetch_bilinear(GpuTexture tex, TextureTaps taps) {
  vec4 t[4];
  [[unroll]] for (uint i = 0u; i < 4u; ++i) t[i] = fetch_texel(tex, taps.texels[i]);
  return blend_taps(t[0], t[1], t[2], t[3], taps.frac);
}

// Texture `ref` at the corner-interpolated coordinates, at the level the
// ray cone gives (lod_base: cone_lod_base for the reference's coordinate
// set); (1, 1, 1, 1) when the slot has no texture.
vec4 sample_texture(GpuTextureRef ref, vec2 uv0, vec2 uv1, vec2 lod_base) {
  if (!HAS_TEXTURES || ref.texture < 0) return vec4(1.0);
  GpuTexture tex = textures[uint(ref.texture)];
  vec2 uv = transform_uv(ref, uv0, uv1);
  float lod = texture_lod_of(tex.width, tex.height, tex.levels, ref.texcoord == 1u ? lod_base.y : lod_base.x);
  TrilinearTaps t = trilinear_taps(tex, uv, lod);
  vec4 level[2];
  [[dont_unroll]] for (uint l = 0u; l < (t.t > 0.0 ? 2u : 1u); ++l) level[l] = fetch_bilinear(tex, l == 0u ? t.a : t.b);
  return t.t > 0.0 ? mix(level[0], level[1], t.t) : level[0];
}

// Texture `ref` at level 0: what sample_texture gives at lod_base -1e30,
// where the level clamps to 0 and the next level's weight is 0, for the
// alpha test and emission. Its own function so that a kernel holds one
// level's taps and texel decodes at each of those places, not two (every
// function is inlined where it is called).
vec4 sample_texture_level0(GpuTextureRef ref, vec2 uv0, vec2 uv1) {
  if (!HAS_TEXTURES || ref.texture < 0) return vec4(1.0);
  GpuTexture tex = textures[uint(ref.texture)];
  TextureTaps taps = texture_taps(mip_level(tex, 0u), transform_uv(ref, uv0, uv1));
  if ((tex.flags & TEXTURE_NEAREST) != 0u) taps.frac = floor(taps.frac + 0.5);
  return fetch_bilinear(tex, taps);
}

vec4 corner_mix(vec4 a, vec4 b, vec4 c, float u, float v) { return (1.0 - u - v) * a + u * b + v * c; }

#endif
