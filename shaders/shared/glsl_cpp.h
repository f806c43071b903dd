// Lets one header declare a GPU struct (or a small function) for both GLSL
// and C++. In C++ the GLSL vector types and built-in functions map to glm;
// in GLSL this header is empty. Shared functions are marked VKRT_FN (inline
// in C++) and write float literals with an f suffix, so that both languages
// evaluate them in single precision. VKRT_PRECISE (GLSL `precise`) keeps the
// GPU compiler from contracting an expression into FMAs the CPU does not use.
#ifndef VKRT_GLSL_CPP_H
#define VKRT_GLSL_CPP_H
#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/integer.hpp>
namespace vkrt::gpu {
using namespace glm;
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uvec2 = glm::uvec2;
using uvec4 = glm::uvec4;
using ivec3 = glm::ivec3;
using uint = uint32_t;
}  // namespace vkrt::gpu
#define VKRT_NAMESPACE_BEGIN namespace vkrt::gpu {
#define VKRT_NAMESPACE_END }
#define VKRT_CONST(type, name, value) inline constexpr type name = value
#define VKRT_FN inline
#define VKRT_PRECISE
#else
#define VKRT_NAMESPACE_BEGIN
#define VKRT_NAMESPACE_END
#define VKRT_CONST(type, name, value) const type name = value
#define VKRT_FN
#define VKRT_PRECISE precise
#endif
#endif
