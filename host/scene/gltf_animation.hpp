// glTF 2.0 animations (§3.11 "Animations", Appendix C "Interpolation")
// evaluated on the host at one instant: the translation, rotation, scale
// and morph weights that an animation's channels give their nodes at time
// t, written into the model before the loader walks it, so that the
// flattened scene is the pose at t (`--time T`, `--animation A`); skins
// follow their joints' posed nodes (gltf_loader.cpp skin_poses).
#pragma once
#include <string>

#include "scene/gltf_internal.hpp"

namespace vkrt::gltf {

// Which animation: "" the first, a decimal index, a name, or "all" (every
// animation at once, in file order: where two animate one target, the
// later file's channel wins; each keeps its own keys). Per channel
// (a channel without a node, e.g. KHR_animation_pointer, is skipped as the
// specification allows): the sampler's input times (SCALAR FLOAT, at
// least one, finite and strictly increasing) and outputs (VEC3 for
// translation and scale, VEC4 for rotation, SCALAR weights, one per morph
// target of the node's mesh; three per key for CUBICSPLINE: in-tangent,
// value, out-tangent). Interpolation:
//   STEP         the value of the last key at or before t;
//   LINEAR       linear between the two keys around t; rotations by
//                spherical interpolation along the shorter arc;
//   CUBICSPLINE  the Hermite spline of Appendix C, the tangents scaled by
//                the keys' interval; rotations normalised after.
// Before the first key and after the last, the end values (each channel
// on its own timeline). Every value is evaluated in double precision.
// Throws vkrt::Error naming the file and the animation, channel or sampler
// on an unknown animation, a channel at a node with a matrix, wrong
// accessor types or counts, or times that do not increase. Returns a line
// for the load log: "animation 0 'Walk' (0 to 3.2 s) at 1.5 s: 12
// channels".
// `info`, when given: the chosen animation's name ("animation 0 'Walk'",
// "all 3 animations") and its keys' range, exactly.
struct AnimationInfo {
  std::string name;
  double first = 0, last = 0;
};
std::string pose_animation(const Source& src, const std::string& which, double t, tinygltf::Model& model,
                           AnimationInfo* info = nullptr);

}  // namespace vkrt::gltf
