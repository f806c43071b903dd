// A deforming glTF scene built in memory for the tests of animation
// (test_pose_pass.cpp, test_viewer.cpp): skins, morph targets and a rigid
// mirrored instance, animated by every interpolation (DeformingDoc below);
// and instances of one mesh animated rigidly (RigidDoc).
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gltf_doc.hpp"

namespace loader_test {

// A grid of n x n vertices in the xy plane (x from 0 to 3), skinned to a
// chain of three joints along x (0, 1, 2), two joints per set, a morph
// target lifting z; the mesh drawn by two skinned nodes (skins 0 and 1,
// sharing the joints, skin 1 bound with the chain shifted by 0.5) and by a
// rigid node mirrored in x.
struct DeformingDoc {
  Doc d;
  int n = 12;

  std::string text() {
    std::vector<vec3> pos;
    std::vector<uint16_t> joints0, joints1;
    std::vector<vec4> weights0, weights1;
    std::vector<vec3> lift, normals, tilt;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const float fx = 3.0f * float(x) / float(n - 1), fy = float(y) / float(n - 1);
        pos.push_back({fx, fy, 0.0f});
        lift.push_back({0.0f, 0.0f, 0.25f * fx});
        normals.push_back(glm::normalize(vec3(0.1f * fx, -0.2f * fy, 1.0f)));
        tilt.push_back({0.3f, 0.0f, 0.0f});
        const int j = std::min(2, int(fx));
        const float f = fx - float(j);
        // Set 0: joint j; set 1: joint j + 1 (or j). Sums run from 0.5 to 1.5 (not 1).
        const float scale = 0.5f + float((x + y) % 3) * 0.5f;
        joints0.insert(joints0.end(), {uint16_t(j), 0, 0, 0});
        weights0.push_back({scale * (1.0f - f), 0, 0, 0});
        joints1.insert(joints1.end(), {uint16_t(std::min(j + 1, 2)), 0, 0, 0});
        weights1.push_back({scale * f, 0, 0, 0});
      }
    std::vector<uint16_t> idx;
    for (int y = 0; y + 1 < n; ++y)
      for (int x = 0; x + 1 < n; ++x) {
        const uint16_t a = uint16_t(y * n + x), b = uint16_t(a + 1), c = uint16_t(a + n), e = uint16_t(c + 1);
        idx.insert(idx.end(), {a, b, c, c, b, e});
      }
    json prim = {{"attributes",
                  {{"POSITION", d.positions(pos)},
                   {"NORMAL", d.positions(normals)},
                   {"JOINTS_0", d.ints(joints0, kUShort, "VEC4", 4, false)},
                   {"WEIGHTS_0", d.vec4s(weights0)},
                   {"JOINTS_1", d.ints(joints1, kUShort, "VEC4", 4, false)},
                   {"WEIGHTS_1", d.vec4s(weights1)}}},
                 {"indices", d.indices(idx)},
                 {"targets", {{{"POSITION", d.positions(lift)}, {"NORMAL", d.positions(tilt)}}}}};
    d.push("meshes", {{"primitives", {prim}}, {"weights", {0.0}}});
    d.push("nodes", {{"name", "j0"}, {"children", {1}}});
    d.push("nodes", {{"name", "j1"}, {"translation", {1, 0, 0}}, {"children", {2}}});
    d.push("nodes", {{"name", "j2"}, {"translation", {1, 0, 0}}});
    d.push("nodes", {{"name", "skinned"}, {"mesh", 0}, {"skin", 0}});
    d.push("nodes", {{"name", "also skinned"}, {"mesh", 0}, {"skin", 1}, {"translation", {9, 9, 9}}});
    d.push("nodes", {{"name", "rigid mirror"}, {"mesh", 0}, {"scale", {-1, 1, 1}}, {"translation", {0, 2, 0}}});
    auto bind = [&](double shift) {
      std::vector<float> f;
      for (int j = 0; j < 3; ++j) {
        const glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(-(j + shift), 0, 0));
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r) f.push_back(float(m[c][r]));
      }
      return d.accessor(d.view(f), kFloat, 3, "MAT4");
    };
    d.push("skins", {{"joints", {0, 1, 2}}, {"inverseBindMatrices", bind(0.0)}});
    d.push("skins", {{"joints", {0, 1, 2}}, {"inverseBindMatrices", bind(0.5)}});
    d.j["scenes"] = {{{"nodes", {0, 3, 4, 5}}}};
    // Animation: j1 turns about z (LINEAR), its keys' quaternions of opposite
    // signs (the shorter arc); j2 turns about y by a spline; the morph
    // weight by a spline; the mirror moves by STEP keys ending at 1 s.
    json anim = {{"name", "wave"}, {"samplers", json::array()}, {"channels", json::array()}};
    auto times = [&](std::vector<float> t) { return d.accessor(d.view(t), kFloat, t.size(), "SCALAR"); };
    auto sampler = [&](int input, int output, const char* interp, int node, const char* path) {
      anim["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", interp}});
      anim["channels"].push_back(
          {{"sampler", anim["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
    };
    const glm::quat q1 = glm::angleAxis(0.6f, glm::vec3(0, 0, 1)), q2 = glm::angleAxis(-0.4f, glm::vec3(0, 0, 1));
    sampler(times({0, 1, 2}), d.vec4s({{0, 0, 0, 1}, {-q1.x, -q1.y, -q1.z, -q1.w}, {q2.x, q2.y, q2.z, q2.w}}), "LINEAR",
            1, "rotation");
    const glm::quat r = glm::angleAxis(0.9f, glm::vec3(0, 1, 0));
    sampler(times({0, 2}),
            d.vec4s({{0, 0, 0, 0}, {0, 0, 0, 1}, {0.3f, 0, 0, 0}, {0, 0.2f, 0, 0}, {r.x, r.y, r.z, r.w}, {0, 0, 0, 0}}),
            "CUBICSPLINE", 2, "rotation");
    const std::vector<float> w = {0.0f, 0.0f, 1.5f, -0.5f, 1.0f, 0.0f};  // (in, value, out) per key
    sampler(times({0, 2}), d.accessor(d.view(w), kFloat, w.size(), "SCALAR"), "CUBICSPLINE", 3, "weights");
    sampler(times({0, 0.5f, 1}), d.positions({{0, 2, 0}, {0.5f, 2, 0}, {1, 2.5f, 0}}), "STEP", 5, "translation");
    d.j["animations"] = json::array({anim});
    return d.text();
  }
};

// A closed sphere mesh drawn by four nodes, animated rigidly (no skin, no
// morph target): one still; one turning about y (LINEAR, its keys'
// quaternions of opposite signs); one mirrored in x and moved by a cubic
// spline; one scaled to 0 by a STEP key at 1.5 s (then not drawn). The
// file's animation moves instances only, so two levels play it by the top
// level (gpu/rigid_instances.hpp).
struct RigidDoc {
  Doc d;

  std::string text() {
    std::vector<vec3> pos;
    const int stacks = 8, slices = 12;
    auto at = [&](int i, int j) {
      const float theta = 3.14159265f * float(i) / stacks, phi = 6.28318531f * float(j) / slices;
      return vec3(0.6f * std::sin(theta) * std::cos(phi), 0.6f * std::cos(theta), 0.4f * std::sin(theta) * std::sin(phi));
    };
    for (int i = 0; i < stacks; ++i)
      for (int j = 0; j < slices; ++j) {
        const vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), e = at(i, j + 1);
        if (i + 1 < stacks) pos.insert(pos.end(), {a, b, c});
        if (i > 0) pos.insert(pos.end(), {a, c, e});
      }
    d.push("meshes", {{"primitives", {{{"attributes", {{"POSITION", d.positions(pos)}}}}}}});
    d.push("nodes", {{"name", "still"}, {"mesh", 0}, {"translation", {-1.5, 0, 0}}});
    d.push("nodes", {{"name", "turning"}, {"mesh", 0}, {"translation", {0, 0, 0}}});
    d.push("nodes", {{"name", "mirrored"}, {"mesh", 0}, {"translation", {1.5, 0, 0}}, {"scale", {-1, 1.2, 1}}});
    d.push("nodes", {{"name", "vanishing"}, {"mesh", 0}, {"translation", {0, 1.4, 0}}});
    d.j["scenes"] = {{{"nodes", {0, 1, 2, 3}}}};
    json anim = {{"name", "rigid"}, {"samplers", json::array()}, {"channels", json::array()}};
    auto times = [&](std::vector<float> t) { return d.accessor(d.view(t), kFloat, t.size(), "SCALAR"); };
    auto sampler = [&](int input, int output, const char* interp, int node, const char* path) {
      anim["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", interp}});
      anim["channels"].push_back(
          {{"sampler", anim["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
    };
    const glm::quat q1 = glm::angleAxis(1.2f, glm::vec3(0, 1, 0)), q2 = glm::angleAxis(2.6f, glm::vec3(0, 1, 0));
    sampler(times({0, 1, 2}), d.vec4s({{0, 0, 0, 1}, {-q1.x, -q1.y, -q1.z, -q1.w}, {q2.x, q2.y, q2.z, q2.w}}), "LINEAR",
            1, "rotation");
    sampler(times({0, 2}),
            d.positions({{0, 0, 0}, {1.5f, 0, 0}, {0, 0.8f, 0}, {0, -0.6f, 0}, {1.5f, 0.3f, -0.4f}, {0, 0, 0}}),
            "CUBICSPLINE", 2, "translation");
    sampler(times({0, 1.5f}), d.positions({{1, 1, 1}, {0, 0, 0}}), "STEP", 3, "scale");
    d.j["animations"] = json::array({anim});
    return d.text();
  }
};

}  // namespace loader_test
