// Ray and hit records. Their layout is also the on-disk format of
// `vkrt trace` (docs/formats.md): little-endian, 32-byte rays, 16-byte hits.
#ifndef VKRT_RAY_H
#define VKRT_RAY_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, HIT_NONE, 0xFFFFFFFFu);

struct Ray {
  vec4 origin_tmin;  // xyz = origin, w = tmin
  vec4 dir_tmax;     // xyz = direction (not necessarily unit), w = tmax
};

struct Hit {
  float t;     // +inf on a miss
  uint prim;   // primitive id, HIT_NONE on a miss
  float u;     // barycentric of v1
  float v;     // barycentric of v2
};

VKRT_NAMESPACE_END
#endif
