// Mouse and keyboard to camera moves (the maths is render/camera_rig.hpp):
//   left drag: orbit around the pivot; shift + left or middle drag: pan;
//   wheel: zoom; right drag: look around (fly mode); W/S forward/back, A/D
//   left/right, E/Q up/down, shift x5 faster. (F and R, which frame the
//   scene and reset the camera, are the viewer's keys: viewer_input.cpp.)
#pragma once
#include <vulkan/vulkan.h>

#include "render/camera_rig.hpp"
#include "view/window.hpp"

namespace vkrt::view {

// Radians of orbit or look per pixel of mouse motion.
inline constexpr double ORBIT_RADIANS_PER_PIXEL = 0.005;
inline constexpr double LOOK_RADIANS_PER_PIXEL = 0.003;

// Applies one frame's input; `mouse` / `keys` false when the overlay has
// them. `seconds`: the frame's duration, for fly speed.
void apply_camera_input(CameraRig& rig, const FrameInput& input, const Window& window, VkExtent2D extent, double seconds,
                        bool mouse, bool keys);

}  // namespace vkrt::view
