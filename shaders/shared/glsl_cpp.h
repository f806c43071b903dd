// Lets one header declare a GPU struct for both GLSL and C++.
// In C++ the GLSL vector types map to glm; in GLSL this header is empty.
#ifndef VKRT_GLSL_CPP_H
#define VKRT_GLSL_CPP_H
#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace vkrt::gpu {
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uvec2 = glm::uvec2;
using uvec4 = glm::uvec4;
using uint = uint32_t;
}  // namespace vkrt::gpu
#define VKRT_NAMESPACE_BEGIN namespace vkrt::gpu {
#define VKRT_NAMESPACE_END }
#define VKRT_CONST(type, name, value) inline constexpr type name = value
#else
#define VKRT_NAMESPACE_BEGIN
#define VKRT_NAMESPACE_END
#define VKRT_CONST(type, name, value) const type name = value
#endif
#endif
