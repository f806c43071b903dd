// Compile-time checks that the C++ view of the light and environment structs
// matches their std430 layout in GLSL (shaders/shared/light_sampling.h,
// environment.h).
#include <cstddef>

#include "environment.h"
#include "light_sampling.h"

namespace vkrt::gpu {

static_assert(sizeof(LightAliasEntry) == 16);
static_assert(offsetof(LightAliasEntry, alias) == 4 && offsetof(LightAliasEntry, pdf) == 8);
static_assert(offsetof(LightAliasEntry, alias_pdf) == 12);
static_assert(sizeof(GpuLightDistribution) == 16 && offsetof(GpuLightDistribution, total_power) == 4);

static_assert(sizeof(GpuEnvironment) == 16);
static_assert(offsetof(GpuEnvironment, height) == 4 && offsetof(GpuEnvironment, power) == 8);

}  // namespace vkrt::gpu
