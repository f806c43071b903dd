// Triangle as the traversal reads it: in BVH leaf order, with the scene's
// primitive id in v0.w (as uint bits). Layout: std430, 48 bytes.
#ifndef VKRT_TRIANGLE_H
#define VKRT_TRIANGLE_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

struct GpuTriangle {
  vec4 v0;  // xyz = vertex 0, w = uintBitsToFloat(primitive id)
  vec4 v1;  // xyz = vertex 1, w unused (0)
  vec4 v2;  // xyz = vertex 2, w unused (0)
};

VKRT_NAMESPACE_END
#endif
