// The alpha test of masked and blended materials, called by the traversal
// for every triangle a ray hits (traverse_leaf.glsl TRAVERSE_ALPHA_TEST):
// alpha = base colour factor x base colour texture (level 0) x COLOR_0;
// MASK compares it with the cutoff, BLEND keeps the hit with probability
// alpha (stochastic transparency: alpha_random of the ray's seed and the
// primitive). The one place a trace kernel reads a texture. Requires the
// buffers material_ids, materials, texcoords, colors, textures, texels,
// and HAS_TEXTURES, HAS_COLORS (bool expressions) before inclusion.
#ifndef VKRT_ALPHA_TEST_GLSL
#define VKRT_ALPHA_TEST_GLSL
#include "texture_sample.glsl"

bool traversal_accepts(uint slot, uint prim, float u, float v, uint seed) {
  GpuMaterial m = materials[material_ids[prim]];
  if (m.alpha_mode == ALPHA_OPAQUE) return true;
  float alpha = m.base_color.a;
  if (HAS_TEXTURES && m.base_color_texture.texture >= 0) {
    vec4 uvs = corner_mix(texcoords[3u * prim], texcoords[3u * prim + 1u], texcoords[3u * prim + 2u], u, v);
    alpha *= sample_texture_level0(m.base_color_texture, uvs.xy, uvs.zw).a;
  }
  if (HAS_COLORS) alpha *= corner_mix(colors[3u * prim], colors[3u * prim + 1u], colors[3u * prim + 2u], u, v).a;
  return alpha_passes(m.alpha_mode, alpha, m.emissive.w, alpha_random(seed, prim + g_prim_offset));
}

#endif
