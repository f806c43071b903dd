// Bounds-checked accessor reads. glTF 2.0 references: §3.6.2 "Accessors",
// §3.6.2.3 "Sparse Accessors", §3.6.2.4 "Data Alignment" (byteStride),
// §3.6.1 "Buffers and Buffer Views", §3.11 "Animations" (the int-to-float
// table for normalized components), KHR_mesh_quantization (component types).
#include "scene/gltf_accessor.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <type_traits>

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

// ---- formats: which (type, component type, normalized) each semantic allows

// One allowed component type; `normalized` -1: either.
struct Format {
  int component;
  int normalized;
};
constexpr int kEither = -1;
constexpr int B = TINYGLTF_COMPONENT_TYPE_BYTE, UB = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
              S = TINYGLTF_COMPONENT_TYPE_SHORT, US = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
              F = TINYGLTF_COMPONENT_TYPE_FLOAT;

struct Allowed {
  std::vector<int> types;
  std::vector<Format> core, quantized;  // quantized: added by KHR_mesh_quantization
};

Allowed allowed(Semantic s) {
  const std::vector<Format> any8or16 = {{B, kEither}, {UB, kEither}, {S, kEither}, {US, kEither}};
  const std::vector<Format> snorm = {{B, 1}, {S, 1}};
  switch (s) {
    case Semantic::Position: return {{TINYGLTF_TYPE_VEC3}, {{F, 0}}, any8or16};
    case Semantic::Normal: return {{TINYGLTF_TYPE_VEC3}, {{F, 0}}, snorm};
    case Semantic::Tangent: return {{TINYGLTF_TYPE_VEC4}, {{F, 0}}, snorm};
    case Semantic::Texcoord: return {{TINYGLTF_TYPE_VEC2}, {{F, 0}, {UB, 1}, {US, 1}}, any8or16};
    case Semantic::Color:
      return {{TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, {{F, 0}, {UB, 1}, {US, 1}}, {}};
    case Semantic::TargetPosition: return {{TINYGLTF_TYPE_VEC3}, {{F, 0}}, {{B, kEither}, {S, kEither}}};
    case Semantic::TargetNormal:
    case Semantic::TargetTangent: return {{TINYGLTF_TYPE_VEC3}, {{F, 0}}, snorm};
    case Semantic::AnimTime: return {{TINYGLTF_TYPE_SCALAR}, {{F, 0}}, {}};
    case Semantic::AnimVec3: return {{TINYGLTF_TYPE_VEC3}, {{F, 0}}, {}};
    case Semantic::AnimRotation: return {{TINYGLTF_TYPE_VEC4}, {{F, 0}, {B, 1}, {UB, 1}, {S, 1}, {US, 1}}, {}};
    case Semantic::AnimWeights: return {{TINYGLTF_TYPE_SCALAR}, {{F, 0}, {B, 1}, {UB, 1}, {S, 1}, {US, 1}}, {}};
    case Semantic::Joints: return {{TINYGLTF_TYPE_VEC4}, {{UB, 0}, {US, 0}}, {}};
    case Semantic::Weights: return {{TINYGLTF_TYPE_VEC4}, {{F, 0}, {UB, 1}, {US, 1}}, {}};
    case Semantic::InverseBind: return {{TINYGLTF_TYPE_MAT4}, {{F, 0}}, {}};
  }
  return {};
}

std::string describe(const std::vector<int>& types, const std::vector<Format>& formats) {
  std::string t;
  for (int type : types) t += std::string(t.empty() ? "" : " or ") + type_name(type);
  std::string c;
  for (size_t i = 0; i < formats.size(); ++i) {
    const Format& f = formats[i];
    c += i == 0 ? "" : i + 1 == formats.size() ? " or " : ", ";
    c += std::string(f.normalized == 1 ? "normalized " : "") + component_name(f.component);
  }
  return t + " of " + c;
}

bool matches(const std::vector<Format>& formats, const tinygltf::Accessor& acc) {
  for (const Format& f : formats)
    if (f.component == acc.componentType && (f.normalized == kEither || f.normalized == int(acc.normalized)))
      return true;
  return false;
}

void check_format(const Source& src, const tinygltf::Accessor& acc, int index,
                  const std::string& role, Semantic semantic) {
  const Allowed a = allowed(semantic);
  const bool type_ok = std::find(a.types.begin(), a.types.end(), acc.type) != a.types.end();
  if (type_ok && (matches(a.core, acc) || (src.mesh_quantization && matches(a.quantized, acc))))
    return;
  std::string got = std::string(type_name(acc.type)) + " of " + (acc.normalized ? "normalized " : "") +
                    component_name(acc.componentType);
  std::vector<Format> expected = a.core;
  if (src.mesh_quantization) expected.insert(expected.end(), a.quantized.begin(), a.quantized.end());
  std::string message = label(index, role) + " has the wrong type: " + got + ", expected " +
                        describe(a.types, expected);
  if (!src.mesh_quantization && type_ok && matches(a.quantized, acc))
    message += " (KHR_mesh_quantization allows it, but the file does not use that extension)";
  src.fail(message);
}

// ---- locating bytes ----------------------------------------------------------

// An accessor without a buffer view has count zeros (then its sparse
// values): no byte of the file backs them, so at most this many (1M
// elements, 16 MiB as VEC4 floats).
constexpr size_t kMaxZeroElements = size_t(1) << 20;

size_t element_size(const tinygltf::Accessor& acc) {
  return size_t(tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType))) *
         size_t(tinygltf::GetNumComponentsInType(uint32_t(acc.type)));
}

// Checks that every element of the accessor lies inside its buffer view;
// no data for an accessor without one.
Elements locate(const Source& src, const tinygltf::Accessor& acc, const std::string& what) {
  Elements e{nullptr, element_size(acc), acc.count};
  if (acc.bufferView < 0) {
    // Its zeros cost memory that no byte of the file bounds: cap them.
    if (acc.count > kMaxZeroElements)
      src.fail(what + " has no buffer view and " + std::to_string(acc.count) + " elements; vkrt reads at most " +
               std::to_string(kMaxZeroElements) + " elements without a buffer view (no byte of the file backs them)");
    return e;
  }
  const ByteRange view = buffer_view_bytes(src, acc.bufferView, what);
  const size_t stride = src.model.bufferViews[size_t(acc.bufferView)].byteStride;
  if (stride != 0) {  // 0: tightly packed (§3.6.2.4)
    if (stride < e.stride)
      src.fail(what + ": its buffer view " + std::to_string(acc.bufferView) + " has byteStride " +
               std::to_string(stride) + ", less than the " + std::to_string(e.stride) +
               "-byte elements");
    e.stride = stride;
  }
  if (acc.count == 0) return e;
  const u128 begin = acc.byteOffset;
  const u128 end = begin + u128(e.stride) * (acc.count - 1) + element_size(acc);
  if (end > view.size)
    src.fail(what + " reads bytes [" + to_string(begin) + ", " + to_string(end) +
             ") beyond its buffer view of " + std::to_string(view.size) + " bytes");
  e.data = view.data + acc.byteOffset;
  return e;
}

// `count` tightly packed elements of `size` bytes at `offset` of a sparse
// buffer view (whose byteStride must be undefined).
const uint8_t* sparse_bytes(const Source& src, int view, int offset, size_t count, size_t size,
                            const std::string& what) {
  const ByteRange bytes = buffer_view_bytes(src, view, what);
  if (const size_t stride = src.model.bufferViews[size_t(view)].byteStride; stride != 0)
    src.fail(what + ": its buffer view " + std::to_string(view) + " has byteStride " +
             std::to_string(stride) + ", but sparse data must be tightly packed (no byteStride)");
  if (offset < 0) src.fail(what + " has byteOffset " + std::to_string(offset) + ", below 0");
  const u128 end = u128(offset) + u128(count) * size;
  if (end > bytes.size)
    src.fail(what + " reads bytes [" + std::to_string(offset) + ", " + to_string(end) +
             ") beyond its buffer view of " + std::to_string(bytes.size) + " bytes");
  return bytes.data + offset;
}

template <class T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

uint32_t load_index(const uint8_t* p, int component) {
  switch (component) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<uint16_t>(p);
    default: return load<uint32_t>(p);
  }
}

// The sparse substitution (§3.6.2.3): `count` strictly increasing indices,
// each below the accessor's count, and as many tightly packed values of the
// accessor's element type. Calls put(index, value bytes) for each.
template <class Put>
void apply_sparse(const Source& src, const tinygltf::Accessor& acc, const std::string& what, Put put) {
  if (!acc.sparse.isSparse) return;
  const auto& sp = acc.sparse;
  if (sp.count < 1 || size_t(sp.count) > acc.count)
    src.fail(what + " has a sparse count of " + std::to_string(sp.count) + ", expected 1 to its " +
             std::to_string(acc.count) + " elements");
  const int ic = sp.indices.componentType;
  if (ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    src.fail(what + " has sparse indices of " + component_name(ic) +
             ", expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  const size_t isize = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(ic)));
  const size_t n = size_t(sp.count), esize = element_size(acc);
  const uint8_t* indices =
      sparse_bytes(src, sp.indices.bufferView, sp.indices.byteOffset, n, isize, what + " sparse indices");
  const uint8_t* values =
      sparse_bytes(src, sp.values.bufferView, sp.values.byteOffset, n, esize, what + " sparse values");
  for (size_t j = 0; j < n; ++j) {
    const uint32_t i = load_index(indices + j * isize, ic);
    if (i >= acc.count)
      src.fail(what + " sparse index " + std::to_string(j) + " is " + std::to_string(i) +
               ", beyond its " + std::to_string(acc.count) + " elements");
    if (j > 0 && i <= load_index(indices + (j - 1) * isize, ic))
      src.fail(what + " sparse index " + std::to_string(j) + " is " + std::to_string(i) +
               ", not above the one before it: sparse indices must strictly increase");
    put(i, values + j * esize);
  }
}

// ---- conversion to float ----------------------------------------------------

// §3.11's table: normalized integers to [0, 1] or [-1, 1]; others as is.
template <class T>
float to_float(T c, bool normalized) {
  if constexpr (std::is_same_v<T, float>) {
    return c;
  } else {
    if (!normalized) return float(c);
    if constexpr (std::is_signed_v<T>)
      return std::max(float(c) / float(std::numeric_limits<T>::max()), -1.0f);
    else
      return float(c) / float(std::numeric_limits<T>::max());
  }
}

template <class T>
void convert(const uint8_t* p, int n, bool normalized, float* out) {
  for (int c = 0; c < n; ++c) out[c] = to_float(load<T>(p + c * sizeof(T)), normalized);
}

using Converter = void (*)(const uint8_t*, int, bool, float*);

Converter converter(int component) {
  switch (component) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return convert<int8_t>;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return convert<uint8_t>;
    case TINYGLTF_COMPONENT_TYPE_SHORT: return convert<int16_t>;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return convert<uint16_t>;
    default: return convert<float>;
  }
}

// The accessor's elements as floats, `Vec::length()` per element (fewer
// components than that leave `fill` in the rest), base then sparse.
template <class Vec>
std::vector<Vec> read_floats(const Source& src, int index, Semantic semantic, const std::string& role,
                             const Vec& fill) {
  const auto& acc = find(src, index, role);
  check_format(src, acc, index, role, semantic);
  const std::string what = label(index, role);
  const Elements e = locate(src, acc, what);
  const int n = tinygltf::GetNumComponentsInType(uint32_t(acc.type));
  std::vector<Vec> out(e.count, fill);
  const Converter f = converter(acc.componentType);
  if (e.data != nullptr) {
    if (acc.componentType == F && n == Vec::length()) {  // the common case: plain copies
      for (size_t i = 0; i < e.count; ++i) std::memcpy(&out[i], e.at(i), sizeof(Vec));
    } else {
      for (size_t i = 0; i < e.count; ++i) f(e.at(i), n, acc.normalized, &out[i][0]);
    }
  } else {
    // No buffer view: zeros (§3.6.2.3; the schema: "When undefined, the
    // accessor MUST be initialized with zeros"), which sparse data may
    // replace (or an extension such as Draco, which vkrt refuses).
    for (Vec& v : out)
      for (int c = 0; c < n; ++c) v[c] = 0.0f;
  }
  apply_sparse(src, acc, what, [&](uint32_t i, const uint8_t* p) { f(p, n, acc.normalized, &out[i][0]); });
  return out;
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
             ") beyond buffer " + std::to_string(bv.buffer) + (data_uri ? "" : name_suffix(buffer.uri)) +
             " of " + std::to_string(buffer.data.size()) + " bytes");
  return {buffer.data.data() + bv.byteOffset, bv.byteLength};
}

size_t readable_count(const Source& src, int index) {
  try {
    const auto& acc = find(src, index, "");
    locate(src, acc, "");
    return acc.count;
  } catch (const Error&) {
    return 0;  // reading it will say why
  }
}

std::vector<glm::vec3> read_vec3(const Source& src, int index, Semantic semantic, const std::string& role) {
  CHECK(semantic == Semantic::Position || semantic == Semantic::Normal || semantic == Semantic::TargetPosition ||
        semantic == Semantic::TargetNormal || semantic == Semantic::TargetTangent || semantic == Semantic::AnimVec3);
  return read_floats(src, index, semantic, role, glm::vec3(0.0f));
}

std::vector<glm::vec4> read_vec4(const Source& src, int index, Semantic semantic, const std::string& role) {
  CHECK(semantic == Semantic::Tangent || semantic == Semantic::Color || semantic == Semantic::AnimRotation ||
        semantic == Semantic::Joints || semantic == Semantic::Weights);
  return read_floats(src, index, semantic, role, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

std::vector<float> read_scalars(const Source& src, int index, Semantic semantic, const std::string& role) {
  CHECK(semantic == Semantic::AnimTime || semantic == Semantic::AnimWeights);
  std::vector<glm::vec1> v = read_floats(src, index, semantic, role, glm::vec1(0.0f));
  std::vector<float> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[i] = v[i].x;
  return out;
}

namespace {
// Sixteen floats as read_floats fills them (MAT4 FLOAT has no padding).
struct Floats16 {
  float v[16];
  static constexpr int length() { return 16; }
  float& operator[](int i) { return v[i]; }
};
}  // namespace

std::vector<glm::mat4> read_mat4(const Source& src, int index, const std::string& role) {
  Floats16 zero{};
  const std::vector<Floats16> v = read_floats(src, index, Semantic::InverseBind, role, zero);
  std::vector<glm::mat4> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) std::memcpy(&out[i], v[i].v, sizeof(float) * 16);
  return out;
}

std::vector<glm::vec2> read_texcoords(const Source& src, int index, const std::string& role) {
  return read_floats(src, index, Semantic::Texcoord, role, glm::vec2(0.0f));
}

std::vector<uint32_t> read_indices(const Source& src, int index, const std::string& role) {
  const auto& acc = find(src, index, role);
  const int c = acc.componentType;
  if (acc.type != TINYGLTF_TYPE_SCALAR ||
      (c != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && c != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       c != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
    src.fail(label(index, role) + " has the wrong type: " + type_name(acc.type) + " of " +
             component_name(c) + ", expected SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  const std::string what = label(index, role);
  const Elements e = locate(src, acc, what);
  std::vector<uint32_t> out(e.count, 0u);
  if (e.data != nullptr) {
    switch (c) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        for (size_t i = 0; i < e.count; ++i) out[i] = *e.at(i);
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        for (size_t i = 0; i < e.count; ++i) out[i] = load<uint16_t>(e.at(i));
        break;
      default:
        for (size_t i = 0; i < e.count; ++i) out[i] = load<uint32_t>(e.at(i));
    }
  }
  apply_sparse(src, acc, what, [&](uint32_t i, const uint8_t* p) { out[i] = load_index(p, c); });
  return out;
}

}  // namespace vkrt::gltf
