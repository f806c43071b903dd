// Compile check for shaders/shared/bsdf.h as GLSL (not built by CMake):
//   glslangValidator --target-env vulkan1.2 -V -Ishaders/shared tests/data/bsdf_compile_check.comp -o /tmp/x.spv
// Calls every function of the header so that none is left uncompiled.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bsdf.h"

layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Values { vec4 values[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  vec4 v = values[i];
  BsdfInput m;
  m.base_color = v.xyz;
  m.metallic = v.w;
  m.roughness = fract(v.w * 7.0f);
  ShadingFrame frame = make_frame(normalize(v.xyz + vec3(0.0f, 0.0f, 1.0f)));
  vec3 wo = to_local(frame, normalize(vec3(0.3f, 0.2f, 1.0f)));
  BsdfSample s = bsdf_sample(m, wo, v.xy, v.z);
  vec3 f = bsdf_eval(m, wo, s.wi);
  float pdf = bsdf_pdf(m, wo, s.wi);
  float w_bsdf = power_heuristic(pdf, s.pdf);
  vec3 h = sample_ggx_vndf(wo, bsdf_alpha(m.roughness), v.yz);
  vec3 c = sample_cosine_local(v.zw);
  float extra = ggx_d(h, 0.25f) + ggx_smith_v(wo, c, 0.25f) + ggx_reflection_pdf(wo, c, 0.25f) +
                schlick_weight(wo.z) + ggx_lambda_length(c, 0.5f) + bsdf_specular_probability(m, wo) +
                bsdf_half_vector(wo, c).z + float(s.lobe);
  values[i] = vec4(to_world(frame, s.wi) + s.weight * w_bsdf + f, pdf + extra);
}
