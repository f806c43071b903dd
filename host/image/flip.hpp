// LDR-FLIP, the perceptual image difference of
//   P. Andersson, J. Nilsson, T. Akenine-Moller, M. Oskarsson, K. Astrom,
//   M. D. Fairchild, "FLIP: A Difference Evaluator for Alternating Images",
//   Proc. ACM Comput. Graph. Interact. Tech. 3(2) (HPG 2020),
// with the constants of NVIDIA's reference implementation (NVlabs/flip,
// flip-evaluator 1.7). Our own code; tests/test_flip.cpp checks it against
// values computed by flip-evaluator (tools/flip-validate).
//
// Inputs are linear RGB (Image, alpha ignored), clamped to [0, 1] first, as
// flip-evaluator's LDR mode does after decoding sRGB. For HDR content this is
// LDR-FLIP of the clamped image, not HDR-FLIP (docs/commands.md).
#pragma once
#include <vector>

#include "image/image.hpp"

namespace vkrt {

// Pixels per degree of visual angle for an observer distance_m from a monitor
// monitor_width_m wide showing resolution_x pixels across.
constexpr float flip_pixels_per_degree(float distance_m, float resolution_x, float monitor_width_m) {
  return distance_m * (resolution_x / monitor_width_m) * (3.14159265358979f / 180.0f);
}

struct FlipOptions {
  // The default viewing conditions: 0.7 m from a 0.7 m wide 3840-pixel
  // monitor, about 67.02 pixels per degree.
  float ppd = flip_pixels_per_degree(0.7f, 3840.0f, 0.7f);
};

// Per-pixel FLIP error in [0, 1], row-major like Image. Throws vkrt::Error
// if the sizes differ or the images are empty.
std::vector<float> flip_error_map(const Image& reference, const Image& test, const FlipOptions& options = {});
// The mean of flip_error_map.
double mean_flip(const Image& reference, const Image& test);

}  // namespace vkrt
