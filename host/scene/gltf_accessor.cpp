// Bounds-checked accessor reads. glTF 2.0 references: §3.6.2 "Accessors",
// §3.6.2.4 "Data Alignment" (byteStride), §3.6.1 "Buffers and Buffer Views".
#include "scene/gltf_accessor.hpp"

#include <bit>
#include <cstring>
#include <initializer_list>

namespace vkrt::gltf {
namespace {

static_assert(std::endian::native == std::endian::little,
              "glTF buffers are little-endian; reads below memcpy them as is");

using u128 = unsigned __int128;  // offset + stride * count cannot overflow it

std::string to_string(u128 v) {
  std::string s;
  do {
    s.insert(s.begin(), char('0' + int(v % 10)));
    v /= 10;
  } while (v != 0);
  return s;
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
  }
}

const char* component_name(int component) {
  switch (component) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT: return "INT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "an unknown component type";
  }
}

std::string label(int index, const std::string& role) {
  return "accessor " + std::to_string(index) + " (" + role + ")";
}

// Strided elements of a validated accessor.
struct Elements {
  const uint8_t* data = nullptr;
  size_t stride = 0;
  size_t count = 0;
  const uint8_t* at(size_t i) const { return data + i * stride; }
};

const tinygltf::Accessor& find(const Source& src, int index, const std::string& role) {
  const size_t n = src.model.accessors.size();
  if (index < 0 || size_t(index) >= n)
    src.fail("missing " + label(index, role) + ": the file has " + std::to_string(n) +
             " accessors");
  return src.model.accessors[size_t(index)];
}

void check_format(const Source& src, const tinygltf::Accessor& acc, int index,
                  const std::string& role, int type, std::initializer_list<int> components,
                  const char* expected) {
  bool ok = acc.type == type;
  bool component_ok = false;
  for (int c : components) component_ok = component_ok || acc.componentType == c;
  if (!ok || !component_ok)
    src.fail(label(index, role) + " has the wrong type: " + type_name(acc.type) + " of " +
             component_name(acc.componentType) + ", expected " + expected);
}

// Checks that every element of the accessor lies inside its buffer view.
Elements locate(const Source& src, const tinygltf::Accessor& acc, int index,
                const std::string& role) {
  const std::string what = label(index, role);
  if (acc.sparse.isSparse) src.fail(what + " is sparse: sparse accessors are not supported");
  if (acc.bufferView < 0)  // zeros unless sparse (§3.6.2): no geometry to read
    src.fail(what + " has no buffer view: zero-filled accessors are not supported");
  const ByteRange view = buffer_view_bytes(src, acc.bufferView, what);
  const size_t element = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType))) *
                         size_t(tinygltf::GetNumComponentsInType(uint32_t(acc.type)));
  Elements e{view.data, element, acc.count};
  const size_t stride = src.model.bufferViews[size_t(acc.bufferView)].byteStride;
  if (stride != 0) {  // 0: tightly packed (§3.6.2.4)
    if (stride < element)
      src.fail(what + ": its buffer view " + std::to_string(acc.bufferView) + " has byteStride " +
               std::to_string(stride) + ", less than the " + std::to_string(element) +
               "-byte elements");
    e.stride = stride;
  }
  if (acc.count == 0) return e;
  const u128 begin = acc.byteOffset;
  const u128 end = begin + u128(e.stride) * (acc.count - 1) + element;
  if (end > view.size)
    src.fail(what + " reads bytes [" + to_string(begin) + ", " + to_string(end) +
             ") beyond its buffer view of " + std::to_string(view.size) + " bytes");
  e.data = view.data + acc.byteOffset;
  return e;
}

template <class T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

ByteRange buffer_view_bytes(const Source& src, int view, const std::string& what) {
  const auto& m = src.model;
  if (view < 0 || size_t(view) >= m.bufferViews.size())
    src.fail(what + " refers to missing buffer view " + std::to_string(view) +
             ": the file has " + std::to_string(m.bufferViews.size()) + " buffer views");
  const auto& bv = m.bufferViews[size_t(view)];
  const std::string name = "buffer view " + std::to_string(view) + " (used by " + what + ")";
  if (bv.buffer < 0 || size_t(bv.buffer) >= m.buffers.size())
    src.fail(name + " refers to missing buffer " + std::to_string(bv.buffer) + ": the file has " +
             std::to_string(m.buffers.size()) + " buffers");
  const auto& buffer = m.buffers[size_t(bv.buffer)];
  const bool data_uri = buffer.uri.rfind("data:", 0) == 0;
  const u128 end = u128(bv.byteOffset) + bv.byteLength;
  if (end > buffer.data.size())
    src.fail(name + " spans bytes [" + std::to_string(bv.byteOffset) + ", " + to_string(end) +
             ") beyond buffer " + std::to_string(bv.buffer) + (data_uri ? "" : quoted(buffer.uri)) +
             " of " + std::to_string(buffer.data.size()) + " bytes");
  return {buffer.data.data() + bv.byteOffset, bv.byteLength};
}

std::vector<glm::vec3> read_vec3(const Source& src, int index, const std::string& role) {
  const auto& acc = find(src, index, role);
  check_format(src, acc, index, role, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT},
               "VEC3 of FLOAT");
  const Elements e = locate(src, acc, index, role);
  std::vector<glm::vec3> out(e.count);
  for (size_t i = 0; i < e.count; ++i)
    out[i] = {load<float>(e.at(i)), load<float>(e.at(i) + 4), load<float>(e.at(i) + 8)};
  return out;
}

std::vector<glm::vec2> read_texcoords(const Source& src, int index, const std::string& role) {
  const auto& acc = find(src, index, role);
  check_format(src, acc, index, role, TINYGLTF_TYPE_VEC2,
               {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
               "VEC2 of FLOAT, UNSIGNED_BYTE or UNSIGNED_SHORT");
  const Elements e = locate(src, acc, index, role);
  std::vector<glm::vec2> out(e.count);
  for (size_t i = 0; i < e.count; ++i) {
    const uint8_t* p = e.at(i);
    switch (acc.componentType) {  // normalized unsigned ints: c / (2^n - 1) (§3.6.2)
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        out[i] = glm::vec2(p[0], p[1]) / 255.0f;
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        out[i] = glm::vec2(load<uint16_t>(p), load<uint16_t>(p + 2)) / 65535.0f;
        break;
      default:
        out[i] = {load<float>(p), load<float>(p + 4)};
    }
  }
  return out;
}

std::vector<uint32_t> read_indices(const Source& src, int index, const std::string& role) {
  const auto& acc = find(src, index, role);
  check_format(src, acc, index, role, TINYGLTF_TYPE_SCALAR,
               {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
               "SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  const Elements e = locate(src, acc, index, role);
  std::vector<uint32_t> out(e.count);
  for (size_t i = 0; i < e.count; ++i) {
    switch (acc.componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[i] = *e.at(i); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: out[i] = load<uint16_t>(e.at(i)); break;
      default: out[i] = load<uint32_t>(e.at(i));
    }
  }
  return out;
}

}  // namespace vkrt::gltf
