// Bounds-checked reads of glTF accessors (glTF 2.0 §3.6.2 "Accessors"),
// sparse ones included (§3.6.2.3), in the component types glTF core and
// KHR_mesh_quantization allow for each attribute. Every index, offset,
// stride and count is checked against the file before a byte is read;
// problems throw vkrt::Error naming the accessor and its use.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/gltf_internal.hpp"

namespace vkrt::gltf {

// What an accessor holds, which decides the accessor types and component
// types it may use (§3.7.2.1 and §3.7.2.2 tables; KHR_mesh_quantization's
// "Extending Mesh Attributes" and "Extending Morph Target Attributes"
// tables when the file uses that extension).
enum class Semantic {
  Position,        // VEC3 FLOAT; quantized: (UNSIGNED_)BYTE/SHORT, normalized or not
  Normal,          // VEC3 FLOAT; quantized: normalized BYTE/SHORT
  Tangent,         // VEC4 FLOAT; quantized: normalized BYTE/SHORT
  Texcoord,        // VEC2 FLOAT, normalized UNSIGNED_BYTE/SHORT; quantized: any 8/16-bit
  Color,           // VEC3/VEC4 FLOAT, normalized UNSIGNED_BYTE/SHORT
  TargetPosition,  // morph target deltas: VEC3 FLOAT; quantized: BYTE/SHORT, normalized or not
  TargetNormal,    // VEC3 FLOAT; quantized: normalized BYTE/SHORT
  TargetTangent,   // VEC3 FLOAT; quantized: normalized BYTE/SHORT
  // Animation samplers (§3.11): input times; translation and scale
  // outputs (and EXT_mesh_gpu_instancing's TRANSLATION and SCALE);
  // rotation outputs (and its ROTATION; normalized integers allowed); weights.
  AnimTime,        // SCALAR FLOAT
  AnimVec3,        // VEC3 FLOAT
  AnimRotation,    // VEC4 FLOAT, normalized BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT
  AnimWeights,     // SCALAR FLOAT, normalized BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT
  // Skins (§3.7.3): JOINTS_n, WEIGHTS_n, a skin's inverseBindMatrices.
  Joints,          // VEC4 UNSIGNED_BYTE/UNSIGNED_SHORT (not normalized)
  Weights,         // VEC4 FLOAT, normalized UNSIGNED_BYTE/UNSIGNED_SHORT
  InverseBind,     // MAT4 FLOAT
};

// `role` says what the accessor is for, e.g. "POSITION of mesh 0 'Box'
// primitive 0"; it appears in messages. Integer components convert to
// float as §3.11's table says: normalized c / 255, c / 65535,
// max(c / 127, -1), max(c / 32767, -1); not normalized, their value.

// Position, Normal, the Target* semantics and AnimVec3.
std::vector<glm::vec3> read_vec3(const Source& src, int accessor, Semantic semantic,
                                 const std::string& role);

// Tangent (VEC4), Color (VEC3 gets alpha 1), AnimRotation, Joints (their
// integer values, exact in float) and Weights.
std::vector<glm::vec4> read_vec4(const Source& src, int accessor, Semantic semantic,
                                 const std::string& role);

// AnimTime, AnimWeights.
std::vector<float> read_scalars(const Source& src, int accessor, Semantic semantic, const std::string& role);

// InverseBind: column-major 4x4 matrices.
std::vector<glm::mat4> read_mat4(const Source& src, int accessor, const std::string& role);

// Texcoord.
std::vector<glm::vec2> read_texcoords(const Source& src, int accessor, const std::string& role);

// SCALAR of UNSIGNED_BYTE/UNSIGNED_SHORT/UNSIGNED_INT (primitive indices).
std::vector<uint32_t> read_indices(const Source& src, int accessor, const std::string& role);

// The accessor's element count when its elements lie inside its buffer
// view (or are at most the zeros vkrt reads without one), else 0: what a
// read can return, for estimates made before reading (its read throws).
size_t readable_count(const Source& src, int accessor);

// The bytes [offset, offset + length) of a buffer view, checked against its
// buffer. `what` names the user, e.g. "image 2".
struct ByteRange {
  const uint8_t* data = nullptr;
  size_t size = 0;
};
ByteRange buffer_view_bytes(const Source& src, int view, const std::string& what);

}  // namespace vkrt::gltf
