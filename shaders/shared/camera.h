// The camera of the render pass (RenderParams): the direction of the
// pinhole ray through image position `pos` (in pixels from the top left
// corner; a pixel's centre is (x + 0.5, y + 0.5)), and the thin lens's
// change to it. Shared with the CPU reference.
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

// The thin lens (depth of field; pbrt-v4's PerspectiveCamera): the ray
// through image position pos leaves from a point of the lens disk and
// passes through the point the pinhole ray reaches at depth
// focus_distance, so that plane is sharp and the rest blurs with its
// distance from it. The disk point is radius sqrt(u.x) at angle
// 2 pi u.y on the lens, whose axes are right * right_w and up * up_w
// (RenderParams: the camera's right and up scaled to the lens radius).
// The direction keeps a forward component of 1 (the pinhole direction
// minus offset / focus_distance, the offset orthogonal to forward), so a
// hit's t stays its depth along the view axis.
VKRT_FN vec3 lens_offset(vec3 right, float right_w, vec3 up, float up_w, vec2 u) {
  VKRT_PRECISE float r = sqrt(u.x);
  VKRT_PRECISE float phi = 6.28318530717958647692f * u.y;
  VKRT_PRECISE vec3 offset = (r * cos(phi) * right_w) * right + (r * sin(phi) * up_w) * up;
  return offset;
}

VKRT_FN vec3 lens_direction(vec3 pinhole_direction, vec3 offset, float focus_distance) {
  VKRT_PRECISE vec3 dir = pinhole_direction - offset / focus_distance;
  return dir;
}

VKRT_NAMESPACE_END
#endif
