// The tone curves of the display pass (display.comp) and of its CPU mirror
// (render/tone_map.cpp), one definition for both: the colour after
// exposure, per channel, to display-linear [0, 1] before sRGB encoding.
//   TONE_CLAMP     min(c, 1): exact for colours in [0, 1], highlights clip.
//   TONE_REINHARD  c / (1 + c): never clips, flattens the whole range.
//   TONE_ACES      Narkowicz's fit (2015) of the ACES reference rendering
//                  and output transforms, x (2.51 x + 0.03) /
//                  (x (2.43 x + 0.59) + 0.14) clamped to [0, 1], on c as
//                  it is (without the fit's 0.6 exposure, which darkens
//                  mid-tones by about a stop: mid-grey 0.18 shows at 0.27).
//                  A filmic toe and shoulder: a white surface lit to 1.0
//                  shows at 0.80 (sRGB 232), so its shading stays visible,
//                  and highlights roll off instead of clipping. The default
//                  of vkrt render and vkrt view.
#ifndef VKRT_TONE_CURVE_H
#define VKRT_TONE_CURVE_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, TONE_CLAMP, 0u);
VKRT_CONST(uint, TONE_REINHARD, 1u);
VKRT_CONST(uint, TONE_ACES, 2u);

VKRT_FN float tone_curve(float c, uint curve) {
  if (curve == TONE_REINHARD) return c / (1.0f + c);
  if (curve == TONE_ACES) {
    VKRT_PRECISE float y = (c * (2.51f * c + 0.03f)) / (c * (2.43f * c + 0.59f) + 0.14f);
    return y > 0.0f ? min(y, 1.0f) : 0.0f;  // NaN gives 0
  }
  return c;  // TONE_CLAMP: the sRGB encoding clamps
}

VKRT_NAMESPACE_END
#endif
