#include "textured_glb.hpp"

#include <cstdint>
#include <cstring>

namespace vkrt::fuzz {
namespace {

void append_u32(std::string& out, uint32_t v) {
  char b[4];
  std::memcpy(b, &v, 4);  // GLB is little-endian, as is every host vkrt builds on
  out.append(b, 4);
}

void append_floats(std::string& out, std::initializer_list<float> values) {
  for (float v : values) {
    char b[4];
    std::memcpy(b, &v, 4);
    out.append(b, 4);
  }
}

}  // namespace

std::string textured_glb(const std::string& image) {
  // BIN: 3 positions (36 bytes), 3 texture coordinates (24 bytes), the image.
  std::string bin;
  append_floats(bin, {0, 0, 0, 1, 0, 0, 0, 1, 0});
  append_floats(bin, {0, 1, 1, 1, 0, 0});
  bin += image;
  const std::string image_size = std::to_string(image.size());
  std::string json = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"scene":0,"nodes":[{"mesh":0}],)"
                     R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"material":0}]}],)"
                     R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
                     R"("textures":[{"source":0,"sampler":0}],"samplers":[{"magFilter":9729,"minFilter":9987}],)"
                     R"("images":[{"bufferView":2,"mimeType":"image/png"}],)"
                     R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
                     R"("min":[0,0,0],"max":[1,1,0]},{"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"}],)"
                     R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},)"
                     R"({"buffer":0,"byteOffset":36,"byteLength":24},)"
                     R"({"buffer":0,"byteOffset":60,"byteLength":)" +
                     image_size + R"(}],"buffers":[{"byteLength":)" + std::to_string(bin.size()) + "}]}";
  // Chunks are 4-byte aligned: JSON padded with spaces, BIN with zeros.
  while (json.size() % 4 != 0) json += ' ';
  while (bin.size() % 4 != 0) bin += '\0';
  std::string glb = "glTF";
  append_u32(glb, 2);
  append_u32(glb, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
  append_u32(glb, uint32_t(json.size()));
  glb += "JSON";
  glb += json;
  append_u32(glb, uint32_t(bin.size()));
  glb.append("BIN\0", 4);
  glb += bin;
  return glb;
}

}  // namespace vkrt::fuzz
