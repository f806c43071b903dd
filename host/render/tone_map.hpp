// Display transform for 8-bit output: exposure (in stops) and a tone curve,
// then sRGB encoding (write_png). Float outputs (EXR, PFM) stay linear.
#pragma once
#include <string>

#include "image/image.hpp"

namespace vkrt {

struct ToneMap {
  enum Curve { Clamp, Reinhard } curve = Clamp;  // clamp: min(x, 1); reinhard: x / (1 + x)
  float exposure = 0.0f;                         // stops: colours are scaled by 2^exposure
};

// Parses "clamp" / "reinhard"; throws vkrt::Error.
ToneMap::Curve parse_tone_curve(const std::string& curve);

Image apply_tone_map(const Image& linear, const ToneMap& tone);

// Throws unless `path` ends in .png, .exr or .pfm.
void check_image_path(const std::string& path);

// PNG: tone mapped, 8-bit sRGB; EXR / PFM: the linear colours as rendered.
void write_render_image(const std::string& path, const Image& linear, const ToneMap& tone);

}  // namespace vkrt
