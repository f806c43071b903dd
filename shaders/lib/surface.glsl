// The surface at a hit (material.h make_surface) from the scene's buffers:
// texture fetches with trilinear filtering at the ray cone's level, vertex
// colours, interpolated and normal-mapped shading normals. Requires the
// shading kernel's bindings and feature constants (wf_shade.comp). The CPU
// mirror (render/cpu_surface.cpp) does the same in C++ with the same
// shared functions.
#ifndef VKRT_SURFACE_GLSL
#define VKRT_SURFACE_GLSL
#include "texture_sample.glsl"

// The corners' attribute slots of primitive `prim` (3 prim + 0, 1, 2), or
// of an instance's triangle that mirrors its mesh (corners 1 and 2
// swapped, as its world triangle's vertices are: instance.h).
uvec3 corner_slots(uint prim, bool mirrored) {
  return 3u * prim + (mirrored ? uvec3(0u, 2u, 1u) : uvec3(0u, 1u, 2u));
}

// The surface of the triangle `tri` (world space) whose attributes are
// primitive `prim`'s at the corner slots `c` (corner_slots), at
// barycentrics (u, v), met by a ray of direction `dir` whose cone is
// `cone_width` wide there; ng is the facing geometric normal. Normals and
// tangents come through corner_normal and corner_tangent (wf_shade.comp:
// the instance's transform where the hit is an instance's).
Surface surface_at(uint prim, uvec3 c, GpuTriangle tri, float u, float v, vec3 ng, vec3 dir, float cone_width) {
  GpuMaterial m = materials[material_ids[prim]];
  vec3 ns = ng;
  if (HAS_NORMALS) ns = facing_shading_normal(corner_normal(c.x), corner_normal(c.y), corner_normal(c.z), u, v, ng);
  vec4 base_tex = vec4(1.0), mr_tex = vec4(1.0), occ_tex = vec4(1.0), emissive_tex = vec4(1.0), colour = vec4(1.0);
  if (HAS_TEXTURES) {
    vec4 c0 = texcoords[c.x], c1 = texcoords[c.y], c2 = texcoords[c.z];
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
      vec4 tangent = corner_mix(corner_tangent(c.x), corner_tangent(c.y), corner_tangent(c.z), u, v);
      ns = normal_mapped(ns, tangent, tex[4].xyz, m.factors.z);
    }
  }
  if (HAS_COLORS) colour = corner_mix(colors[c.x], colors[c.y], colors[c.z], u, v);
  Surface s = make_surface(m, base_tex, mr_tex, occ_tex, emissive_tex, colour, ns);
  if (!HAS_EMISSION) s.emission = vec3(0.0);
  return s;
}

#endif
