#include "scene/gltf_animation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <glm/gtc/quaternion.hpp>

#include "scene/gltf_accessor.hpp"

namespace vkrt::gltf {
namespace {

enum class Interpolation { Step, Linear, CubicSpline };

// A channel's evaluated value, waiting to be written into its node.
struct Posed {
  int node;
  std::string path;           // translation, rotation, scale, weights
  std::vector<double> value;  // 3, 4 or one per morph target
};

const tinygltf::Animation& choose(const Source& src, const std::string& which, int& index) {
  const auto& animations = src.model.animations;
  if (animations.empty()) src.fail("--time: the file has no animation");
  if (which.empty()) {
    index = 0;
    return animations[0];
  }
  char* end = nullptr;
  const long n = std::strtol(which.c_str(), &end, 10);
  if (*end == '\0' && !which.empty() && which[0] != '-') {
    if (n < 0 || size_t(n) >= animations.size())
      src.fail("--animation " + which + ": the file has " + std::to_string(animations.size()) + " animations");
    index = int(n);
    return animations[size_t(n)];
  }
  std::string names;
  for (size_t i = 0; i < animations.size(); ++i) {
    if (animations[i].name == which) {
      index = int(i);
      return animations[i];
    }
    names += (i ? ", " : "") + std::to_string(i) + name_suffix(animations[i].name);
  }
  src.fail("--animation '" + which + "': no animation has that name (the file has " + names + "; or give all)");
}

Interpolation interpolation_of(const Source& src, const std::string& what, const std::string& name) {
  if (name.empty() || name == "LINEAR") return Interpolation::Linear;
  if (name == "STEP") return Interpolation::Step;
  if (name == "CUBICSPLINE") return Interpolation::CubicSpline;
  src.fail(what + " has interpolation '" + name + "', expected LINEAR, STEP or CUBICSPLINE");
}

// The morph targets of `node`'s mesh (its first primitive's, which every
// primitive shares, §3.7.2.2).
size_t target_count(const Source& src, int node) {
  const int mesh = src.model.nodes[size_t(node)].mesh;
  if (mesh < 0 || size_t(mesh) >= src.model.meshes.size() || src.model.meshes[size_t(mesh)].primitives.empty())
    return 0;
  return src.model.meshes[size_t(mesh)].primitives[0].targets.size();
}

// Hermite basis at s in [0, 1] (Appendix C).
void hermite(double s, double& v0, double& b0, double& v1, double& a1) {
  const double s2 = s * s, s3 = s2 * s;
  v0 = 2 * s3 - 3 * s2 + 1;
  b0 = s3 - 2 * s2 + s;
  v1 = -2 * s3 + 3 * s2;
  a1 = s3 - s2;
}

// The sampler's value at t: `c` components per value; `values` per key
// (three per key for cubic splines: in-tangent, value, out-tangent).
std::vector<double> sample(const std::vector<float>& times, const std::vector<double>& values, size_t c,
                           Interpolation interp, double t, bool rotation) {
  const size_t keys = times.size();
  const size_t per_key = interp == Interpolation::CubicSpline ? 3 : 1;
  auto value = [&](size_t k) {  // the key's value (the middle element of a spline key)
    const size_t at = (k * per_key + (per_key == 3 ? 1 : 0)) * c;
    return std::vector<double>(values.begin() + long(at), values.begin() + long(at + c));
  };
  auto element = [&](size_t k, size_t which) {
    const size_t at = (k * per_key + which) * c;
    return std::vector<double>(values.begin() + long(at), values.begin() + long(at + c));
  };
  std::vector<double> out;
  if (keys == 1 || t <= double(times.front())) {
    out = value(0);
  } else if (t >= double(times.back())) {
    out = value(keys - 1);
  } else {
    const size_t k = size_t(std::upper_bound(times.begin(), times.end(), float(t)) - times.begin()) - 1;
    const size_t k1 = std::min(k + 1, keys - 1);
    const double t0 = times[k], t1 = times[k1], td = t1 - t0;
    const double s = td > 0 ? std::clamp((t - t0) / td, 0.0, 1.0) : 0.0;
    if (interp == Interpolation::Step) {
      out = value(k);
    } else if (interp == Interpolation::Linear) {
      const std::vector<double> a = value(k), b = value(k1);
      if (rotation) {
        const glm::dquat q0(a[3], a[0], a[1], a[2]), q1(b[3], b[0], b[1], b[2]);
        const glm::dquat q = glm::slerp(glm::normalize(q0), glm::normalize(q1), s);  // the shorter arc
        out = {q.x, q.y, q.z, q.w};
      } else {
        out.resize(c);
        for (size_t i = 0; i < c; ++i) out[i] = a[i] + (b[i] - a[i]) * s;
      }
    } else {
      double h0, g0, h1, g1;
      hermite(s, h0, g0, h1, g1);
      const std::vector<double> v0 = element(k, 1), b0 = element(k, 2), v1 = element(k1, 1), a1 = element(k1, 0);
      out.resize(c);
      for (size_t i = 0; i < c; ++i) out[i] = h0 * v0[i] + td * g0 * b0[i] + h1 * v1[i] + td * g1 * a1[i];
    }
  }
  if (rotation) {
    const double len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
    if (len > 0 && std::isfinite(len))
      for (double& x : out) x /= len;
  }
  return out;
}

// Animation `index`'s channels evaluated at t into `posed`; its keys' range
// widens [first, last].
void pose_one(const Source& src, int index, double t, std::vector<Posed>& posed, double& first, double& last) {
  const tinygltf::Animation& anim = src.model.animations[size_t(index)];
  const std::string name = "animation " + std::to_string(index) + name_suffix(anim.name);
  for (size_t ci = 0; ci < anim.channels.size(); ++ci) {
    const auto& ch = anim.channels[ci];
    const std::string what = name + " channel " + std::to_string(ci);
    if (ch.target_node < 0) continue;  // no node (an extension's target): ignored, as §3.11 allows
    if (size_t(ch.target_node) >= src.model.nodes.size())
      src.fail(what + " targets missing node " + std::to_string(ch.target_node) + ": the file has " +
               std::to_string(src.model.nodes.size()) + " nodes");
    if (!src.model.nodes[size_t(ch.target_node)].matrix.empty())
      src.fail(what + " animates node " + std::to_string(ch.target_node) +
               ", which has a matrix (an animated node must give translation, rotation and scale)");
    if (ch.sampler < 0 || size_t(ch.sampler) >= anim.samplers.size())
      src.fail(what + " refers to missing sampler " + std::to_string(ch.sampler) + ": the animation has " +
               std::to_string(anim.samplers.size()) + " samplers");
    const auto& sm = anim.samplers[size_t(ch.sampler)];
    const std::string sampler = name + " sampler " + std::to_string(ch.sampler);
    const Interpolation interp = interpolation_of(src, sampler, sm.interpolation);
    const std::vector<float> times = read_scalars(src, sm.input, Semantic::AnimTime, sampler + " input");
    if (times.empty()) src.fail(sampler + " has no keys");
    for (size_t k = 0; k < times.size(); ++k)
      if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1])))
        src.fail(sampler + " input time " + std::to_string(k) + " (" + std::to_string(times[k]) +
                 ") is not finite or does not increase");
    first = std::min(first, double(times.front()));
    last = std::max(last, double(times.back()));
    const std::string& path = ch.target_path;
    size_t c = 0;
    std::vector<double> values;
    const std::string role = sampler + " output (" + path + ")";
    if (path == "translation" || path == "scale") {
      c = 3;
      for (const glm::vec3& v : read_vec3(src, sm.output, Semantic::AnimVec3, role)) values.insert(values.end(), {v.x, v.y, v.z});
    } else if (path == "rotation") {
      c = 4;
      for (const glm::vec4& v : read_vec4(src, sm.output, Semantic::AnimRotation, role))
        values.insert(values.end(), {v.x, v.y, v.z, v.w});
    } else if (path == "weights") {
      c = target_count(src, ch.target_node);
      if (c == 0) src.fail(what + " animates the weights of node " + std::to_string(ch.target_node) + ", whose mesh has no morph targets");
      for (float w : read_scalars(src, sm.output, Semantic::AnimWeights, role)) values.push_back(w);
    } else {
      src.fail(what + " has target path '" + path + "', expected translation, rotation, scale or weights");
    }
    const size_t per_key = interp == Interpolation::CubicSpline ? 3 : 1;
    if (values.size() != times.size() * per_key * c)
      src.fail(role + " has " + std::to_string(values.size() / c) + " values for " + std::to_string(times.size()) +
               " keys, expected " + std::to_string(times.size() * per_key) + " (" +
               (per_key == 3 ? "in-tangent, value and out-tangent per key" : "one per key") +
               (path == "weights" ? ", each of " + std::to_string(c) + " weights" : std::string()) + ")");
    posed.push_back({ch.target_node, path, sample(times, values, c, interp, t, path == "rotation")});
  }
}

}  // namespace

std::string pose_animation(const Source& src, const std::string& which, double t, tinygltf::Model& model,
                           AnimationInfo* info) {
  std::vector<Posed> posed;
  double first = INFINITY, last = -INFINITY;
  std::string name;
  if (which == "all") {  // every animation, in file order (a later one's channel wins on the same target)
    if (src.model.animations.empty()) src.fail("--time: the file has no animation");
    for (size_t i = 0; i < src.model.animations.size(); ++i) pose_one(src, int(i), t, posed, first, last);
    name = src.model.animations.size() == 1 ? "animation 0" + name_suffix(src.model.animations[0].name)
                                            : "all " + std::to_string(src.model.animations.size()) + " animations";
  } else {
    int index = 0;
    const tinygltf::Animation& anim = choose(src, which, index);
    pose_one(src, index, t, posed, first, last);
    name = "animation " + std::to_string(index) + name_suffix(anim.name);
  }
  for (const Posed& p : posed) {
    auto& node = model.nodes[size_t(p.node)];
    if (p.path == "translation") node.translation = p.value;
    else if (p.path == "rotation") node.rotation = p.value;
    else if (p.path == "scale") node.scale = p.value;
    else node.weights = p.value;
  }
  if (info) *info = {name, std::isfinite(first) ? first : 0.0, std::isfinite(last) ? last : 0.0};
  char line[256];
  std::snprintf(line, sizeof line, " (%.6g to %.6g s) at %.6g s: %zu channel%s", std::isfinite(first) ? first : 0.0,
                std::isfinite(last) ? last : 0.0, t, posed.size(), posed.size() == 1 ? "" : "s");
  return name + line;
}

}  // namespace vkrt::gltf
