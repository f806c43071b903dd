// libFuzzer target: the image file readers (image/image.hpp), which choose
// the format by extension: the input's magic picks the extension (PNG, PFM,
// OpenEXR, Radiance .hdr), and anything else is read as .png, where
// stb_image tries every format it knows (JPEG, BMP, GIF, TGA, PSD, ...), as
// `vkrt compare` would on a mislabelled file. An image that reads is also
// made into an environment map (`--env`) and sampled.
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_errors.hpp"
#include "fuzz_image_size.hpp"
#include "fuzz_input_file.hpp"
#include "image/image.hpp"
#include "render/environment.hpp"

namespace {

std::string extension_of(const uint8_t* data, size_t size) {
  auto starts = [&](const char* magic) {
    const size_t n = std::strlen(magic);
    return size >= n && std::memcmp(data, magic, n) == 0;
  };
  if (starts("PF") || starts("Pf")) return ".pfm";
  if (starts("\x76\x2f\x31\x01")) return ".exr";
  if (starts("#?")) return ".hdr";
  return ".png";
}

void read_and_use(const std::string& path) {
  const vkrt::Image image = vkrt::read_image(path);
  const vkrt::EnvironmentMap env = vkrt::make_environment(image, path);
  for (const glm::vec2 u : {glm::vec2(0.0f), glm::vec2(0.5f, 0.25f), glm::vec2(0.999f, 0.999f)}) {
    const vkrt::EnvSample s = env.sample(u);
    env.pdf(s.dir);
    env.radiance(s.dir);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static vkrt::fuzz::InputFile file;
  if (vkrt::fuzz::declares_large_image(data, size)) return 0;
  const std::string extension = extension_of(data, size), path = file.write(data, size, extension);
  if (extension == ".exr") {
    uint32_t w = 0, h = 0;
    vkrt::fuzz::expect_clean([&] { vkrt::read_exr_channels(path, w, h); });  // every layer (the AOV files)
  }
  vkrt::fuzz::expect_clean([&] { read_and_use(path); });
  return 0;
}
