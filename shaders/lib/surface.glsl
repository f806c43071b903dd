// The surface at a hit (material.h make_surface) from the scene's buffers:
// texture fetches with trilinear filtering at the ray cone's level, vertex
// colours, interpolated and normal-mapped shading normals. Requires the
// shading kernel's bindings and feature constants (wf_shade.comp). The CPU
// mirror (render/cpu_surface.cpp) does the same in C++ with the same
// shared functions.
#ifndef VKRT_SURFACE_GLSL
#define VKRT_SURFACE_GLSL
#include "texture_sample.glsl"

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
    // The slots in one rolled loop: one copy of sample_texture, not five.
    const uint slots = HAS_NORMAL_MAPS ? 5u : HAS_EMISSION ? 4u : 3u;
    vec4 tex[5] = vec4[5](vec4(1.0), vec4(1.0), vec4(1.0), vec4(1.0), vec4(1.0));
    [[dont_unroll]] for (uint i = 0u; i < slots; ++i) {
      GpuTextureRef ref = i == 0u   ? m.base_color_texture
                          : i == 1u ? m.metallic_roughness_texture
                          : i == 2u ? m.occlusion_texture
                          : i == 3u ? m.emissive_texture
                                    : m.normal_texture;
      if (i == 3u && !HAS_EMISSION) continue;
      tex[i] = sample_texture(ref, uvs.xy, uvs.zw, lod);
    }
    base_tex = tex[0];
    mr_tex = tex[1];
    occ_tex = tex[2];
    if (HAS_EMISSION) emissive_tex = tex[3];
    if (HAS_NORMAL_MAPS && m.normal_texture.texture >= 0) {
      vec4 tangent = corner_mix(tangents[3u * prim], tangents[3u * prim + 1u], tangents[3u * prim + 2u], u, v);
      ns = normal_mapped(ns, tangent, tex[4].xyz, m.factors.z);
    }
  }
  if (HAS_COLORS) colour = corner_mix(colors[3u * prim], colors[3u * prim + 1u], colors[3u * prim + 2u], u, v);
  Surface s = make_surface(m, base_tex, mr_tex, occ_tex, emissive_tex, colour, ns);
  if (!HAS_EMISSION) s.emission = vec3(0.0);
  return s;
}

#endif
