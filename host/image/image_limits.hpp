// The largest image vkrt decodes, stated once: glTF textures (PNG, JPEG),
// environment maps and vkrt compare's inputs (PNG, EXR, PFM, HDR). Every
// reader checks the size the file's header declares before it decodes (or
// allocates) a pixel.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace vkrt {

// At most 16384 pixels a side (the maxImageDimension2D of most GPUs) and
// 2^27 pixels in all (16384 x 8192: 2 GiB as float RGBA, 512 MiB as RGBA8).
constexpr uint64_t kMaxImageSide = 16384;
constexpr uint64_t kMaxImagePixels = uint64_t(1) << 27;

// "" when width x height is within the limits, else the reason, e.g.
// "declares 100000x100000 pixels, beyond vkrt's image limit (at most 16384
// pixels a side and 134217728 pixels in all)". Zero sizes are a problem too.
std::string image_size_problem(uint64_t width, uint64_t height);

// The width and height a PNG's IHDR chunk declares (false when `bytes` do
// not start with the PNG signature and IHDR). stb_image's own check of a
// header beyond 2^30 bytes of pixels reports "unknown image type"; this
// lets the message say the size.
bool png_declared_size(const uint8_t* bytes, size_t size, uint64_t& width, uint64_t& height);

// While one is alive, each allocation stb_image makes on this thread is
// refused (the decode fails "outofmem") above what an image of width x
// height can need: 16 bytes a pixel (float RGBA, 16-bit channels) and
// 1 MiB. A PNG whose zlib stream inflates far beyond its declared size
// (a "zip bomb") then fails instead of growing its buffer without bound.
class StbAllocationLimit {
 public:
  StbAllocationLimit(uint64_t width, uint64_t height);
  ~StbAllocationLimit();
  StbAllocationLimit(const StbAllocationLimit&) = delete;
  StbAllocationLimit& operator=(const StbAllocationLimit&) = delete;

 private:
  size_t previous_;
};

// stb_image's STBI_MALLOC / STBI_REALLOC / STBI_FREE (host/scene/gltf_loader.cpp
// compiles stb_image with them).
void* stbi_limited_malloc(size_t bytes);
void* stbi_limited_realloc(void* p, size_t bytes);
void stbi_limited_free(void* p);

}  // namespace vkrt
