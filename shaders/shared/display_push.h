// The display pass (display.comp): turns the accumulation image's sums into
// the 8-bit display image that the window shows and `vkrt render` writes as
// PNG. std430 push constants. Per pixel, with (r, g, b, w) the sums:
//   DISPLAY_TONE_MAPPED  c = (r, g, b) / w * exposure_scale, then the tone
//                        curve (tone_curve.h: clamp, reinhard, aces), then
//                        8-bit sRGB encoding;
//   DISPLAY_COLOUR       c = (r, g, b) / w clamped, 8-bit sRGB encoding;
//   DISPLAY_SCALAR       x = r / w (the mean over all samples) mapped through
//                        the colour scale over [0, range_max];
//   DISPLAY_SCALAR_HITS  x = r / g (the mean over the samples that hit),
//                        mapped as above and blended with miss_colour by the
//                        share of samples that missed, 1 - g / w.
// A pixel without samples (w = 0) is black. The output is stored as 8-bit
// codes through the display image's R8G8B8A8_UINT view (an integer store
// is exact). 8-bit sRGB encoding is exact:
// the code is the number of thresholds below the value (SRGB8_THRESHOLDS
// floats: the smallest float whose exact encoding rounds up to the next
// code, computed on the host, image/image.hpp), so the GPU and the CPU
// encode every float alike.
#ifndef VKRT_DISPLAY_PUSH_H
#define VKRT_DISPLAY_PUSH_H
#include "glsl_cpp.h"
#include "tone_curve.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, DISPLAY_BINDING_ACCUM, 0u);       // image rgba32f (readonly)
VKRT_CONST(uint, DISPLAY_BINDING_OUTPUT, 1u);      // image rgba8 (writeonly)
VKRT_CONST(uint, DISPLAY_BINDING_THRESHOLDS, 2u);  // float[SRGB8_THRESHOLDS]
VKRT_CONST(uint, DISPLAY_BINDINGS, 3u);
VKRT_CONST(uint, DISPLAY_WORKGROUP_SIZE, 8u);      // 8 x 8 invocations
VKRT_CONST(uint, SRGB8_THRESHOLDS, 255u);

VKRT_CONST(uint, DISPLAY_TONE_MAPPED, 0u);
VKRT_CONST(uint, DISPLAY_COLOUR, 1u);
VKRT_CONST(uint, DISPLAY_SCALAR, 2u);
VKRT_CONST(uint, DISPLAY_SCALAR_HITS, 3u);


struct DisplayPush {
  vec4 miss_colour;      // display space (already sRGB-encoded), 0..1
  float exposure_scale;  // 2^exposure
  uint curve;            // TONE_*
  uint mode;             // DISPLAY_*
  float range_max;       // scalar modes: the value at the top of the colour scale
};

VKRT_NAMESPACE_END
#endif
