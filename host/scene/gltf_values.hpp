// Checked reads of extension properties (tinygltf keeps them as
// tinygltf::Value) and of numbers against their allowed range, each failure
// one vkrt::Error naming the file, the object and the property. Not a
// public header: the loader's.
#pragma once
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "scene/gltf_internal.hpp"

namespace vkrt::gltf {

// Shortest round-trip-ish form of a number for messages: 0.5, 1e+30, 2.
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// The extension object `name` of `extensions`, or nullptr.
inline const tinygltf::Value* extension(const tinygltf::ExtensionMap& extensions, const char* name) {
  const auto it = extensions.find(name);
  return it == extensions.end() ? nullptr : &it->second;
}

// Member `key` of object `obj`, or nullptr.
inline const tinygltf::Value* member(const tinygltf::Value& obj, const char* key) {
  return obj.IsObject() && obj.Has(key) ? &obj.Get(key) : nullptr;
}

inline double number(const Source& src, const std::string& what, const char* field, const tinygltf::Value& v) {
  if (!v.IsNumber()) src.fail(what + " " + field + " is not a number");
  return v.GetNumberAsDouble();
}

inline int integer(const Source& src, const std::string& what, const char* field, const tinygltf::Value& v) {
  if (!v.IsInt()) src.fail(what + " " + field + " is not an integer");
  return v.GetNumberAsInt();
}

template <size_t N>
std::array<double, N> numbers(const Source& src, const std::string& what, const char* field,
                              const tinygltf::Value& v) {
  if (!v.IsArray() || v.ArrayLen() != N)
    src.fail(what + " " + field + " is not an array of " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  for (size_t i = 0; i < N; ++i) out[i] = number(src, what, field, v.Get(int(i)));
  return out;
}

// Fails unless lo <= v <= hi (NaN fails too).
inline void check_range(const Source& src, const std::string& what, const std::string& field, double v,
                        double lo, double hi) {
  if (!(v >= lo && v <= hi))
    src.fail(what + " has " + field + " " + num(v) + ", outside [" + num(lo) + ", " + num(hi) + "]");
}

inline void check_at_least(const Source& src, const std::string& what, const std::string& field, double v,
                           double lo) {
  if (!(v >= lo) || std::isinf(v)) src.fail(what + " has " + field + " " + num(v) + ", expected a finite number >= " + num(lo));
}

}  // namespace vkrt::gltf
