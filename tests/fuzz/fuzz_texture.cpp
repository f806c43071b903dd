// libFuzzer target: texture decoding as the glTF loader does it
// (scene/gltf_textures.cpp: stb_image to RGBA8, then the mip levels of the
// shading data): the input is the encoded image of a textured triangle's
// base colour texture (textured_glb.hpp). An image that does not decode is a
// warning there, so strict loading makes it the error this target expects.
#include <cstdint>
#include <string>

#include "fuzz_image_size.hpp"
#include "scene/gltf_loader.hpp"
#include "scene_invariants.hpp"
#include "textured_glb.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (vkrt::fuzz::declares_large_image(data, size)) return 0;
  const std::string glb = vkrt::fuzz::textured_glb(std::string(reinterpret_cast<const char*>(data), size));
  vkrt::GltfLoadOptions options;
  options.strict = true;
  vkrt::fuzz::load_and_check([&] { return vkrt::load_gltf_text(glb, "fuzz-texture.glb", options); });
  return 0;
}
