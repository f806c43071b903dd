// The surface at a hit (material.h make_surface) from the scene's buffers:
// texture fetches with trilinear filtering at the ray cone's level, vertex
// colours, interpolated and normal-mapped shading normals; the alpha test
// the traversal calls. Requires the render pass's bindings and feature
// constants (render_main.glsl). The CPU mirror (render/cpu_render.cpp)
// does the same in C++ with the same shared functions.
#ifndef VKRT_SURFACE_GLSL
#define VKRT_SURFACE_GLSL

vec4 fetch_texel(GpuTexture tex, uint index) { return unpack_texel(tex.flags, texels[index]); }

vec4 fetch_bilinear(GpuTexture tex, TextureTaps taps) {
  return blend_taps(fetch_texel(tex, taps.texels.x), fetch_texel(tex, taps.texels.y), fetch_texel(tex, taps.texels.z),
                    fetch_texel(tex, taps.texels.w), taps.frac);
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
  vec4 a = fetch_bilinear(tex, t.a);
  return t.t > 0.0 ? mix(a, fetch_bilinear(tex, t.b), t.t) : a;
}

// Texture `ref` at level 0: what sample_texture gives at lod_base -1e30,
// where the level clamps to 0 and the next level's weight is 0, for the
// alpha test and emission. Its own function so that the kernel holds one
// level's taps and texel decodes at each of those places, not two: every
// function is inlined where it is called, and the alpha test is called
// from every traversal (lavapipe compiled a textured, alpha-tested render
// kernel in 80 s; rendering-benchmarks.md).
vec4 sample_texture_level0(GpuTextureRef ref, vec2 uv0, vec2 uv1) {
  if (!HAS_TEXTURES || ref.texture < 0) return vec4(1.0);
  GpuTexture tex = textures[uint(ref.texture)];
  TextureTaps taps = texture_taps(mip_level(tex, 0u), transform_uv(ref, uv0, uv1));
  if ((tex.flags & TEXTURE_NEAREST) != 0u) taps.frac = floor(taps.frac + 0.5);
  return fetch_bilinear(tex, taps);
}

vec4 corner_mix(vec4 a, vec4 b, vec4 c, float u, float v) { return (1.0 - u - v) * a + u * b + v * c; }

// The surface of primitive `prim` (triangle `tri`) at barycentrics (u, v),
// met by a ray of direction `dir` whose cone is `cone_width` wide there;
// ng is the facing geometric normal.
Surface surface_at(uint prim, GpuTriangle tri, float u, float v, vec3 ng, vec3 dir, float cone_width) {
  GpuMaterial m = materials[material_ids[prim]];
  vec3 ns = ng;
  if (HAS_NORMALS)
    ns = facing_shading_normal(normals[3u * prim].xyz, normals[3u * prim + 1u].xyz, normals[3u * prim + 2u].xyz, u, v, ng);
  vec4 base_tex = vec4(1.0), mr_tex = vec4(1.0), occ_tex = vec4(1.0), emissive_tex = vec4(1.0), colour = vec4(1.0);
  if (HAS_TEXTURES) {
    vec4 c0 = texcoords[3u * prim], c1 = texcoords[3u * prim + 1u], c2 = texcoords[3u * prim + 2u];
    vec4 uvs = corner_mix(c0, c1, c2, u, v);
    float world_area = triangle_area(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz);
    float cos_incidence = dot(ng, dir) / length(dir);
    vec2 lod = vec2(cone_lod_base(uv_area(c0.xy, c1.xy, c2.xy), world_area, cone_width, cos_incidence),
                    cone_lod_base(uv_area(c0.zw, c1.zw, c2.zw), world_area, cone_width, cos_incidence));
    base_tex = sample_texture(m.base_color_texture, uvs.xy, uvs.zw, lod);
    mr_tex = sample_texture(m.metallic_roughness_texture, uvs.xy, uvs.zw, lod);
    occ_tex = sample_texture(m.occlusion_texture, uvs.xy, uvs.zw, lod);
    if (HAS_EMISSION) emissive_tex = sample_texture(m.emissive_texture, uvs.xy, uvs.zw, lod);
    if (HAS_NORMAL_MAPS && m.normal_texture.texture >= 0) {
      vec4 tangent = corner_mix(tangents[3u * prim], tangents[3u * prim + 1u], tangents[3u * prim + 2u], u, v);
      ns = normal_mapped(ns, tangent, sample_texture(m.normal_texture, uvs.xy, uvs.zw, lod).xyz, m.factors.z);
    }
  }
  if (HAS_COLORS) colour = corner_mix(colors[3u * prim], colors[3u * prim + 1u], colors[3u * prim + 2u], u, v);
  Surface s = make_surface(m, base_tex, mr_tex, occ_tex, emissive_tex, colour, ns);
  if (!HAS_EMISSION) s.emission = vec3(0.0);
  return s;
}

// A hash of the pixel and the sample: the seed of a camera sample's rays'
// stochastic alpha (each ray of the sample mixes in its own role).
uint sample_seed(uvec2 pixel, uint k) { return hash_u32(hash_u32(pixel.x + 0x9E3779B9u * pixel.y) ^ k * 0x85EBCA77u); }

// The alpha test of the traversal (traverse.glsl TRAVERSE_ALPHA_TEST):
// alpha = base colour factor x base colour texture (level 0) x COLOR_0.
bool traversal_accepts(uint slot, uint prim, float u, float v, uint seed) {
  GpuMaterial m = materials[material_ids[prim]];
  if (m.alpha_mode == ALPHA_OPAQUE) return true;
  float alpha = m.base_color.a;
  if (HAS_TEXTURES && m.base_color_texture.texture >= 0) {
    vec4 uvs = corner_mix(texcoords[3u * prim], texcoords[3u * prim + 1u], texcoords[3u * prim + 2u], u, v);
    alpha *= sample_texture_level0(m.base_color_texture, uvs.xy, uvs.zw).a;
  }
  if (HAS_COLORS) alpha *= corner_mix(colors[3u * prim], colors[3u * prim + 1u], colors[3u * prim + 2u], u, v).a;
  return alpha_passes(m.alpha_mode, alpha, m.emissive.w, alpha_random(seed, prim));
}

#endif
