// Display transform for 8-bit output: exposure (in stops) and a tone curve,
// then sRGB encoding (write_png). Float outputs (EXR, PFM) stay linear.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "display_push.h"
#include "image/image.hpp"

namespace vkrt {

struct ToneMap {
  // shaders/shared/tone_curve.h: clamp min(x, 1); reinhard x / (1 + x); aces a filmic curve.
  enum Curve { Clamp, Reinhard, Aces } curve = Aces;
  float exposure = 0.0f;  // stops: colours are scaled by 2^exposure
};

// Parses "clamp" / "reinhard" / "aces"; throws vkrt::Error.
ToneMap::Curve parse_tone_curve(const std::string& curve);
std::string tone_curve_name(ToneMap::Curve curve);

Image apply_tone_map(const Image& linear, const ToneMap& tone);

// The display pass's push constants for the shaded view with this tone map.
gpu::DisplayPush tone_map_push(const ToneMap& tone);
// The CPU mirror of that display pass: RGBA8 codes of a linear image
// (tone map, then the exact 8-bit sRGB encoding; alpha 255).
std::vector<uint32_t> tone_map_rgba8(const Image& linear, const ToneMap& tone);

// Throws unless `path` ends in .png, .exr or .pfm.
void check_image_path(const std::string& path);

// True for a .png path (the display pass's 8-bit output), false for the
// float files (.exr, .pfm: the linear colours as rendered).
bool is_png_path(const std::string& path);
bool is_exr_path(const std::string& path);

}  // namespace vkrt
