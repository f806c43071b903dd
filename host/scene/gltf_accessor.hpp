// Bounds-checked reads of glTF accessors (glTF 2.0 §3.6.2 "Accessors").
// Every index, offset, stride and count is checked against the file before a
// byte is read; problems throw vkrt::Error naming the accessor and its use.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/gltf_internal.hpp"

namespace vkrt::gltf {

// `role` says what the accessor is for, e.g. "POSITION of mesh 0 'Box'
// primitive 0"; it appears in messages.

// VEC3 of FLOAT (POSITION, NORMAL).
std::vector<glm::vec3> read_vec3(const Source& src, int accessor, const std::string& role);

// VEC2 of FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT (TEXCOORD_n).
std::vector<glm::vec2> read_texcoords(const Source& src, int accessor, const std::string& role);

// SCALAR of UNSIGNED_BYTE/UNSIGNED_SHORT/UNSIGNED_INT (primitive indices).
std::vector<uint32_t> read_indices(const Source& src, int accessor, const std::string& role);

// The bytes [offset, offset + length) of a buffer view, checked against its
// buffer. `what` names the user, e.g. "image 2".
struct ByteRange {
  const uint8_t* data = nullptr;
  size_t size = 0;
};
ByteRange buffer_view_bytes(const Source& src, int view, const std::string& what);

}  // namespace vkrt::gltf
