// Helpers every compute shader uses.
#ifndef VKRT_COMMON_GLSL
#define VKRT_COMMON_GLSL

// Linear index of this invocation when the host split a large 1D dispatch
// over x and y (ComputePipeline::dispatch).
uint linear_invocation_id() {
  return (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * gl_WorkGroupSize.x +
         gl_LocalInvocationID.x;
}

bool all_finite(vec3 v) { return !any(isnan(v)) && !any(isinf(v)); }

#endif
