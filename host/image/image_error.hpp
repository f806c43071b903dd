// Error of a test image against a reference image (docs/formats.md):
//   rmse: root mean square difference of the linear R, G and B values (not
//         clamped, alpha ignored), over all pixels and the three channels;
//   psnr: 10 log10(1 / mse) dB, peak 1.0 (linear); +infinity for identical
//         colour (mse 0): printed "inf", null in JSON;
//   flip: mean LDR-FLIP (image/flip.hpp), inputs clamped to [0, 1].
#pragma once
#include "image/image.hpp"

namespace vkrt {

struct ImageError {
  double rmse = 0;
  double psnr = 0;
  double flip = 0;
};

// Throws vkrt::Error when the sizes differ.
ImageError compare_images(const Image& a, const Image& b);
double rmse(const Image& a, const Image& b);
double psnr_from_rmse(double rmse);

}  // namespace vkrt
