// The integrators of the shaded view: `direct` (one bounce) and `path`
// (INTEGRATOR in render_push.h), with next-event estimation of every light
// kind and multiple importance sampling (power heuristic) against the BSDF
// (bsdf.h). The CPU mirror (render/cpu_render.cpp) runs the same loop.
// Requires render_main.glsl's bindings, constants and helpers.
#ifndef VKRT_INTEGRATOR_GLSL
#define VKRT_INTEGRATOR_GLSL

// The pick probability of emissive triangle `prim` (power / total), as the
// host built the table from: area x luminance of the emissive factor.
float emitter_probability(uint prim, float area) {
  float power = area * luminance(materials[material_ids[prim]].emissive.xyz);
  return params.emitters.total_power > 0.0 ? power / params.emitters.total_power : 0.0;
}

// The emission of primitive `prim` at barycentrics b (level 0 of its texture).
vec3 emission_at(uint prim, vec2 b) {
  GpuMaterial m = materials[material_ids[prim]];
  vec3 e = m.emissive.xyz;
  if (HAS_TEXTURES && m.emissive_texture.texture >= 0) {
    vec4 uvs = corner_mix(texcoords[3u * prim], texcoords[3u * prim + 1u], texcoords[3u * prim + 2u], b.x, b.y);
    e *= sample_texture_level0(m.emissive_texture, uvs.xy, uvs.zw).rgb;
  }
  return e;
}

// Whether a surface of material `m` emits towards direction `to_viewer`
// given its winding normal: single-sided materials emit from the front.
bool emits_towards(GpuMaterial m, vec3 winding_normal, vec3 to_viewer) {
  return m.double_sided != 0u || dot(winding_normal, to_viewer) > 0.0;
}

vec3 env_radiance(vec3 dir) {
  return env_texels[env_texel_index(params.environment, dir)].rgb * params.env_scale.rgb;
}

uint ray_seed(uint seed, uint depth, uint role) { return hash_u32(seed ^ (depth * 0x27d4eb2du + role * 0x165667b1u)); }

// A shadow ray from p towards wi, to `distance` (inf: unbounded); 1 if it
// escapes (or shadows are off).
float visibility(vec3 p, vec3 wi, float distance, uint seed) {
  if (params.shadows == 0u) return 1.0;
  g_shadow++;
  return trace_counted(Ray(vec4(p, 0.0), vec4(wi, distance)), true, seed).hit.prim == HIT_NONE ? 1.0 : 0.0;
}

// The radiance one camera sample (ray `ray`, sample k of `pixel`) brings.
vec3 integrate(Ray ray, uvec2 pixel, uint k) {
  uint seed = sample_seed(pixel, k);
  uint bounces = INTEGRATOR == INTEGRATOR_PATH ? params.max_bounces : 1u;
  // The direct integrator shades the default light's sky as an ambient
  // term, not as an environment to sample.
  const bool ambient_sky = INTEGRATOR == INTEGRATOR_DIRECT && HAS_DEFAULT_LIGHT;
  const bool env_lights = HAS_ENVIRONMENT && !ambient_sky;
  uint dims = RENDER_DIMS_PER_BOUNCE + (ambient_sky ? params.ao_samples : 0u);
  vec3 radiance = vec3(0.0), beta = vec3(1.0);
  float bsdf_pdf_in = 0.0;  // the pdf of the BSDF sample that made `ray`; 0 for the camera ray
  float cone = 0.0;         // the ray cone's width at its origin
  for (uint depth = 0u;; ++depth) {
    vec3 dir = ray.dir_tmax.xyz;
    if (depth > 0u) g_bounce++;
    TraversalResult r = trace_counted(ray, false, ray_seed(seed, depth, 0u));
    if (r.hit.prim == HIT_NONE) {
      if (depth == 0u && params.env_visible == 0u) {
        radiance += params.background.rgb;
      } else if (env_lights) {
        float w = depth == 0u ? 1.0 : power_heuristic(bsdf_pdf_in, env_pdf(params.environment, dir));
        radiance += beta * w * env_radiance(dir);
      }
      break;
    }
    GpuTriangle tri = triangles[r.leaf_slot];
    vec3 ng = facing_geometric_normal(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, dir);
    float dist = r.hit.t * length(dir);
    cone += dist * params.cone_spread;
    Surface s = surface_at(r.hit.prim, tri, r.hit.u, r.hit.v, ng, dir, cone);
    GpuMaterial m = materials[material_ids[r.hit.prim]];
    vec3 winding = cross(tri.v1.xyz - tri.v0.xyz, tri.v2.xyz - tri.v0.xyz);
    if (HAS_EMISSION && s.emission != vec3(0.0) && emits_towards(m, winding, -dir)) {
      float w = 1.0;
      if (depth > 0u && HAS_AREA_LIGHTS) {
        float area = 0.5 * length(winding);
        float cos_light = dot(winding, -dir) / (2.0 * area * length(dir));
        float light_pdf = pdf_area_to_solid_angle(emitter_probability(r.hit.prim, area) / area, dist * dist, cos_light);
        w = power_heuristic(bsdf_pdf_in, light_pdf);
      }
      radiance += beta * w * s.emission;
    }
    if (depth == bounces) break;  // the last segment only gathers what it sees

    vec3 p = offset_ray(hit_point(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, r.hit.u, r.hit.v), ng);
    vec3 wo_world = -normalize(dir);
    ShadingFrame frame = make_frame(s.ns);
    vec3 wo = to_local(frame, wo_world);
    BsdfInput bsdf = BsdfInput(s.base.rgb, s.metallic, s.roughness);
    uint d0 = 1u + depth * dims;
    // The default light's, the emissive triangle's and the environment's
    // shadow rays are traced together at the end (one traversal in the
    // code instead of three: the driver inlines every call).
    vec3 shadow_dir[3], shadow_light[3];
    float shadow_distance[3];
    uint shadow_role[3], shadows = 0u;

    // Punctual lights (the default light among them): every one, shadowed.
    if (HAS_PUNCTUAL) {
      for (uint i = 0u; i < params.light_count; ++i) {
        LightIncidence li = light_incidence(lights[i], p);
        if (dot(ng, li.wi) <= 0.0) continue;
        vec3 f = bsdf_eval(bsdf, wo, to_local(frame, li.wi));
        if (f == vec3(0.0) || li.irradiance == vec3(0.0)) continue;
        radiance += beta * f * li.irradiance * visibility(p, li.wi, li.distance, ray_seed(seed, depth, 16u + i));
      }
    }
    // The default light (a file without lights): a directional light of
    // irradiance pi (1 - ambient) towards light_dir, so that a white
    // Lambertian surface facing it reflects 1 - ambient as in vkrt's first
    // renderer; and, for the direct integrator, the ambient term of its sky
    // on the base colour, with AO rays when asked for (the path integrator
    // has the sky as a constant environment instead).
    if (HAS_DEFAULT_LIGHT) {
      vec3 l = params.light_dir.xyz;
      if (dot(ng, l) > 0.0) {
        vec3 f = bsdf_eval(bsdf, wo, to_local(frame, l));
        if (f != vec3(0.0)) {
          shadow_dir[shadows] = l;
          shadow_distance[shadows] = 1.0 / 0.0;
          shadow_light[shadows] = beta * f * (BSDF_PI * (1.0 - params.light_dir.w));
          shadow_role[shadows++] = 1u;
        }
      }
    }
    if (ambient_sky) {
      float ao = 1.0;
      if (params.ao_samples > 0u) {
        uint open = 0u;
        for (uint j = 0u; j < params.ao_samples; ++j) {
          vec3 d = cosine_direction(ng, sample_point(params.sampler_kind, params.seed, pixel, k, params.spp, d0 + 5u + j));
          g_ao++;
          if (trace_counted(Ray(vec4(p, 0.0), vec4(d, params.ao_distance)), true, ray_seed(seed, depth, 8u + j)).hit.prim ==
              HIT_NONE)
            open++;
        }
        ao = float(open) / float(params.ao_samples);
      }
      radiance += beta * s.base.rgb * params.light_dir.w * ao * s.occlusion;
    }
    // One emissive triangle, picked by power, a uniform point on it.
    if (HAS_AREA_LIGHTS && params.emitters.count > 0u) {
      vec2 us = sample_point(params.sampler_kind, params.seed, pixel, k, params.spp, d0 + 2u);
      vec2 up = sample_point(params.sampler_kind, params.seed, pixel, k, params.spp, d0 + 3u);
      LightSlot slot = light_slot(params.emitters.count, us);
      LightPick pick = light_pick(emitter_table[slot.slot], slot);
      GpuTriangle et = emitters[pick.index];
      uint prim = floatBitsToUint(et.v0.w);
      vec3 v0 = et.v0.xyz, v1 = et.v1.xyz, v2 = et.v2.xyz;
      vec2 b = triangle_sample_barycentrics(up);
      vec3 lw = cross(v1 - v0, v2 - v0);
      float area = 0.5 * length(lw);
      vec3 q = triangle_point(v0, v1, v2, b);
      vec3 to_light = q - p;
      float d2 = dot(to_light, to_light);
      vec3 wi = to_light / sqrt(d2);
      GpuMaterial lm = materials[material_ids[prim]];
      float cos_light = dot(lw, -wi) / (2.0 * area);
      float light_pdf = pdf_area_to_solid_angle(pick.probability / area, d2, cos_light);
      if (light_pdf > 0.0 && dot(ng, wi) > 0.0 && emits_towards(lm, lw, -wi)) {
        vec3 f = bsdf_eval(bsdf, wo, to_local(frame, wi));
        if (f != vec3(0.0)) {
          // Stop short of the light: its own triangle must not shadow it.
          vec3 q_off = offset_ray(q, dot(lw, wi) < 0.0 ? normalize(lw) : -normalize(lw));
          vec3 to_q = q_off - p;
          float w = power_heuristic(light_pdf, bsdf_pdf(bsdf, wo, to_local(frame, wi)));
          shadow_dir[shadows] = normalize(to_q);
          shadow_distance[shadows] = length(to_q);
          shadow_light[shadows] = beta * f * emission_at(prim, b) * (w / light_pdf);
          shadow_role[shadows++] = 2u;
        }
      }
    }
    // One environment direction, drawn by its radiance.
    if (env_lights && params.environment.power > 0.0) {
      EnvSample es = env_sample(params.environment, sample_point(params.sampler_kind, params.seed, pixel, k, params.spp, d0 + 4u));
      if (es.pdf > 0.0 && dot(ng, es.dir) > 0.0) {
        vec3 f = bsdf_eval(bsdf, wo, to_local(frame, es.dir));
        if (f != vec3(0.0)) {
          float w = power_heuristic(es.pdf, bsdf_pdf(bsdf, wo, to_local(frame, es.dir)));
          shadow_dir[shadows] = es.dir;
          shadow_distance[shadows] = 1.0 / 0.0;
          shadow_light[shadows] = beta * f * env_texels[es.texel].rgb * params.env_scale.rgb * (w / es.pdf);
          shadow_role[shadows++] = 4u;
        }
      }
    }
    for (uint i = 0u; i < shadows; ++i)
      radiance += shadow_light[i] * visibility(p, shadow_dir[i], shadow_distance[i], ray_seed(seed, depth, shadow_role[i]));
    // The BSDF sample: the next ray. On the last bounce it only looks for
    // emitters and the environment: without either it is not traced.
    if (depth + 1u == bounces && !HAS_EMISSION && !env_lights) break;
    vec2 u_dir = sample_point(params.sampler_kind, params.seed, pixel, k, params.spp, d0);
    vec2 u_misc = sample_point(params.sampler_kind, params.seed, pixel, k, params.spp, d0 + 1u);
    BsdfSample bs = bsdf_sample(bsdf, wo, u_dir, u_misc.x);
    if (!(bs.pdf > 0.0) || bs.weight == vec3(0.0)) break;
    vec3 wi_world = to_world(frame, bs.wi);
    if (dot(ng, wi_world) <= 0.0) break;  // into the surface by its geometry: the path ends
    beta *= bs.weight;
    bsdf_pdf_in = bs.pdf;
    if (INTEGRATOR == INTEGRATOR_PATH && depth + 1u >= params.rr_depth) {
      float q = min(max(beta.r, max(beta.g, beta.b)), 0.95);
      if (!(u_misc.y < q)) break;
      beta /= q;
    }
    ray = Ray(vec4(p, 0.0), vec4(wi_world, 1.0 / 0.0));
  }
  return radiance;
}

#endif
