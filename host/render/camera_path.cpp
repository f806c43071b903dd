#include "render/camera_path.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>

#include <nlohmann/json.hpp>

#include "check.hpp"

namespace vkrt {
namespace {

using nlohmann::json;

constexpr float kTwoPi = 6.2831853f;
const glm::vec3 kWorldUp{0.0f, 1.0f, 0.0f};

// a (1 - t) + b t: exactly a at t = 0 and exactly b at t = 1.
template <class T>
T lerp(const T& a, const T& b, float t) {
  return a * (1.0f - t) + b * t;
}

// The first candidate with a part orthogonal to forward that is not tiny,
// made orthogonal (Gram-Schmidt) and unit. Y and Z are never both parallel
// to forward, so the list always ends with a usable one.
glm::vec3 orthogonal_up(glm::vec3 forward, std::initializer_list<glm::vec3> candidates) {
  for (glm::vec3 u : candidates) {
    glm::vec3 v = u - glm::dot(u, forward) * forward;
    float length = glm::length(v);
    if (length > 1e-3f) return v / length;
  }
  glm::vec3 z(0.0f, 0.0f, 1.0f);
  return glm::normalize(z - glm::dot(z, forward) * forward);
}

// Rotation about +Y by the angle of cosine c and sine s.
glm::vec3 rotate_y(glm::vec3 v, float c, float s) { return {c * v.x + s * v.z, v.y, c * v.z - s * v.x}; }

// ---- reading a key file ------------------------------------------------------

struct KeyReader {
  const std::string& path;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw Error(path + ": camera path: " + (where.empty() ? "" : where + ": ") + what);
  }

  static std::string shown(const json& v) {
    std::string s = v.dump();
    return s.size() <= 40 ? s : s.substr(0, 37) + "...";
  }

  // A JSON number as a finite float (1e39 is a finite double, not a float).
  float number(const json& v, const std::string& where) const {
    if (!v.is_number()) fail(where, "expected a number, got " + shown(v));
    float f = float(v.get<double>());
    if (!std::isfinite(f)) fail(where, "non-finite number " + shown(v) + " (out of float range)");
    return f;
  }

  glm::vec3 vec3(const json& v, const std::string& where) const {
    if (!v.is_array() || v.size() != 3) fail(where, "expected an array of 3 numbers, got " + shown(v));
    return {number(v[0], where + "[0]"), number(v[1], where + "[1]"), number(v[2], where + "[2]")};
  }

  CameraKey key(const json& k, const std::string& where) const {
    if (!k.is_object()) fail(where, "expected an object, got " + shown(k));
    for (const auto& item : k.items())
      if (item.key() != "position" && item.key() != "target" && item.key() != "up" && item.key() != "yfov_deg")
        fail(where, "unknown field \"" + item.key() + "\" (expected position, target, up, yfov_deg)");
    for (const char* name : {"position", "target"})
      if (!k.contains(name)) fail(where, std::string("missing \"") + name + "\"");
    CameraKey key;
    key.position = vec3(k["position"], where + ".position");
    key.target = vec3(k["target"], where + ".target");
    if (k.contains("up")) key.up = vec3(k["up"], where + ".up");
    if (k.contains("yfov_deg")) {
      float degrees = number(k["yfov_deg"], where + ".yfov_deg");
      if (!(degrees > 0.0f && degrees < 180.0f))
        fail(where + ".yfov_deg", "must be in (0, 180), got " + shown(k["yfov_deg"]));
      key.yfov = glm::radians(degrees);
    }
    check_directions(key, where);
    return key;
  }

  // The view direction and up must give a camera: in double, so that a tiny
  // but nonzero difference is not lost to float underflow.
  void check_directions(CameraKey& key, const std::string& where) const {
    glm::dvec3 view = glm::dvec3(key.target) - glm::dvec3(key.position);
    if (!(glm::length(view) > 0.0)) fail(where, "position == target: no view direction");
    glm::dvec3 up(key.up);
    if (!(glm::length(up) > 0.0)) fail(where + ".up", "is zero");
    double sine = glm::length(glm::cross(glm::normalize(view), glm::normalize(up)));
    if (!(sine > 1e-6)) fail(where + ".up", "parallel to the view direction (target - position)");
    key.up = glm::vec3(glm::normalize(up));
  }

  std::vector<CameraKey> keys(const json& doc) const {
    if (!doc.is_object()) fail("", "expected an object {\"keys\": [...]}, got " + shown(doc));
    if (!doc.contains("keys")) fail("", "missing \"keys\"");
    const json& list = doc["keys"];
    if (!list.is_array()) fail("keys", "expected an array, got " + shown(list));
    if (list.size() < 2) fail("keys", "needs at least 2 keys, has " + std::to_string(list.size()));
    std::vector<CameraKey> out;
    for (size_t i = 0; i < list.size(); ++i) out.push_back(key(list[i], "keys[" + std::to_string(i) + "]"));
    return out;
  }
};

json parse_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open camera path file");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw Error(path + ": camera path: not valid JSON: " + e.what());
  }
}

}  // namespace

CameraPath CameraPath::orbit(const Camera& /*start*/, glm::vec3 pivot) {
  CameraPath path;
  path.orbit_pivot_ = pivot;  // at() turns the start camera it is given, see orbit_at
  return path;
}

CameraPath CameraPath::load(const std::string& path, const Camera& /*start*/) {
  CameraPath out;
  out.keys_ = KeyReader{path}.keys(parse_file(path));
  return out;
}

Camera CameraPath::at(float s, const Camera& start) const {
  s = s >= 0.0f ? std::min(s, 1.0f) : 0.0f;  // NaN fails s >= 0
  return orbit_pivot_ ? orbit_at(s, start) : keys_at(s, start);
}

Camera CameraPath::frame(uint32_t i, uint32_t frames, const Camera& start) const {
  CHECK_MSG(frames >= 1, "a camera path needs at least one frame");
  return at(frames == 1 ? 0.0f : float(double(i) / double(frames - 1)), start);
}

// Uniform angle: the start camera turned by 2 pi s about the vertical axis
// through the pivot. Distance to the pivot and elevation stay as they are;
// at s = 1 the turn is complete (up to the rounding of 2 pi).
Camera CameraPath::orbit_at(float s, const Camera& start) const {
  float angle = kTwoPi * s;
  float c = std::cos(angle), sn = std::sin(angle);
  Camera camera = start;
  camera.position = *orbit_pivot_ + rotate_y(start.position - *orbit_pivot_, c, sn);
  camera.forward = glm::normalize(rotate_y(start.forward, c, sn));
  camera.up = orthogonal_up(camera.forward, {rotate_y(start.up, c, sn), kWorldUp});
  return camera;
}

// Keys evenly spaced in s: s (n - 1) = i + t picks the segment i and the
// fraction t within it.
Camera CameraPath::keys_at(float s, const Camera& start) const {
  float x = s * float(keys_.size() - 1);
  size_t i = std::min(size_t(x), keys_.size() - 2);
  float t = x - float(i);
  const CameraKey& a = keys_[i];
  const CameraKey& b = keys_[i + 1];
  const CameraKey& nearer = t < 0.5f ? a : b;

  Camera camera;
  camera.position = lerp(a.position, b.position, t);
  // Position and target move linearly; where they meet (two keys that swap
  // them) there is no view direction, and the nearer key's is used.
  glm::vec3 view = lerp(a.target, b.target, t) - camera.position;
  float scale = lerp(glm::length(a.target - a.position), glm::length(b.target - b.position), t);
  if (!(glm::length(view) > 1e-4f * scale)) view = nearer.target - nearer.position;
  camera.forward = glm::normalize(view);
  camera.up = orthogonal_up(camera.forward, {lerp(a.up, b.up, t), nearer.up, kWorldUp});
  float yfov_a = a.yfov > 0.0f ? a.yfov : start.yfov;
  float yfov_b = b.yfov > 0.0f ? b.yfov : start.yfov;
  camera.yfov = lerp(yfov_a, yfov_b, t);
  return camera;
}

}  // namespace vkrt
