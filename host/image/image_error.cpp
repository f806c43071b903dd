#include <cmath>
#include <limits>

#include "check.hpp"
#include "image/flip.hpp"
#include "image/image_error.hpp"

namespace vkrt {
namespace {

void check_same_size(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    throw Error("image sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                std::to_string(b.width) + "x" + std::to_string(b.height));
  if (a.pixels.empty()) throw Error("empty images");
  CHECK(a.pixels.size() == b.pixels.size());
}

}  // namespace

double rmse(const Image& a, const Image& b) {
  check_same_size(a, b);
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      double d = double(a.pixels[i][c]) - double(b.pixels[i][c]);
      sum += d * d;
    }
  return std::sqrt(sum / (3.0 * double(a.pixels.size())));
}

double psnr_from_rmse(double rmse) {
  if (rmse == 0) return std::numeric_limits<double>::infinity();
  return -20.0 * std::log10(rmse);  // 10 log10(1 / mse)
}

ImageError compare_images(const Image& a, const Image& b) {
  ImageError e;
  e.rmse = rmse(a, b);
  e.psnr = psnr_from_rmse(e.rmse);
  e.flip = mean_flip(a, b);
  return e;
}

}  // namespace vkrt
