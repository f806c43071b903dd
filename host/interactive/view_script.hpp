// Scripted viewer runs (vkrt view --script FILE), for tests and benchmarks:
// actions that a person would do with the mouse, the keyboard or the
// window, each at the start of a given frame. One action per line:
//   FRAME ACTION [ARGUMENTS]      frames count from 0; '#' starts a comment
// Actions:
//   resize W H          set the window size (GLFW), as a user dragging its border
//   minimise            iconify the window; the viewer then also acts as a
//                       platform that reports a 0 x 0 framebuffer (Windows;
//                       X11 without a window manager iconifies nothing)
//   restore             restore it
//   builder NAME        switch the BVH builder (rebuilds; the old BVH renders meanwhile)
//   sampler NAME | filter NAME | view MODE | spp-per-frame N|auto
//   integrator direct|path | bounces N
//   shadows on|off | ao N | ao-distance D | exposure STOPS
//   load PATH           load a scene, as dropping the file onto the window
//   screenshot PATH     write the accumulated image (PNG)
//   window-screenshot PATH  write what the window shows, overlay included (PNG)
//   key NAME            press a key: f (frame), r (reset), h (overlay), p (screenshot), escape
//   orbit DX DY         orbit by DX, DY radians | zoom STEPS | pan DX DY
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace vkrt {

struct ViewAction {
  uint32_t frame = 0;
  std::string name;
  std::vector<std::string> args;
  int line = 0;  // in the script, for messages
};

// Parses a script; throws vkrt::Error naming the file and line of the
// first malformed action: unknown action, wrong argument count, a number
// that is not one or out of range (resize 1 to 16384, ao 0 to 1024 and
// spp-per-frame 1 to 1024 integers, ao-distance >= 0, exposure -64 to 64),
// an unknown builder, sampler, filter, view or key, shadows not on/off.
std::vector<ViewAction> load_view_script(const std::string& path);
std::vector<ViewAction> parse_view_script(const std::string& text, const std::string& source);

}  // namespace vkrt
