// Shading shared by the render pass; host/render/cpu_render.cpp mirrors it.
#ifndef VKRT_SHADE_GLSL
#define VKRT_SHADE_GLSL

// Geometric normal, facing against the ray direction.
vec3 facing_normal(vec3 v0, vec3 v1, vec3 v2, vec3 dir) {
  vec3 n = cross(v1 - v0, v2 - v0);
  float len = length(n);
  n = len > 0.0 ? n / len : -dir / length(dir);
  return dot(n, dir) > 0.0 ? -n : n;
}

// base colour * (ambient + (1 - ambient) * max(n . l, 0))
vec3 shade_lambert(vec3 base_color, vec3 n, vec3 light_dir, float ambient) {
  return base_color * (ambient + (1.0 - ambient) * max(dot(n, light_dir), 0.0));
}

#endif
