// The pinhole camera of the render pass (RenderParams): the direction of the
// ray through image position `pos` (in pixels from the top left corner; a
// pixel's centre is (x + 0.5, y + 0.5)). Shared with the CPU reference.
#ifndef VKRT_CAMERA_H
#define VKRT_CAMERA_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_FN vec3 camera_direction(vec3 forward, vec3 right, vec3 up, uint width, uint height, vec2 pos) {
  VKRT_PRECISE float sx = 2.0f * pos.x / float(width) - 1.0f;
  VKRT_PRECISE float sy = 1.0f - 2.0f * pos.y / float(height);
  VKRT_PRECISE vec3 dir = forward + sx * right + sy * up;
  return dir;
}

VKRT_NAMESPACE_END
#endif
