// The camera from the command line: a file's camera, automatic framing, or
// --eye/--look-at/--up/--fov on top of either; printed so that a render can
// be repeated. Shared by vkrt render and vkrt view.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/options.hpp"
#include "scene/scene.hpp"

namespace vkrt::cli {

// --camera, --eye, --look-at, --up, --fov.
std::vector<Option> camera_option_group();

struct CameraChoice {
  Camera camera;
  glm::vec3 look_at{0.0f};  // the point it looks at (turntables turn about it)
  glm::vec3 up{0.0f, 1.0f, 0.0f};  // the up given to look_at_camera (before it is made orthogonal)
  std::string source;       // "file camera 0 'Camera'", "automatic framing", "... with --eye ..."
};

// The camera for a width x height image of `scene`:
//   --camera N|NAME|auto: the file's camera N (from 0) or the one named NAME,
//   or automatic framing (frame_camera); default: the file's first camera,
//   else automatic framing.
//   --eye, --look-at, --up, --fov DEG then replace those parts: with --eye
//   alone the camera looks at the chosen camera's look-at point; with
//   --look-at alone it stays where it is. Automatic framing with --fov frames
//   for that field of view.
// Throws vkrt::Error naming the option for a bad value or camera.
CameraChoice choose_camera(const Args& args, const Scene& scene, uint32_t width, uint32_t height);

// The camera options' syntax (numbers, vectors, the field of view's range),
// before anything is loaded; choose_camera checks the rest against the scene.
void check_camera_options(const Args& args);

// "eye X,Y,Z look-at X,Y,Z up X,Y,Z fov DEG": the values as --eye, --look-at,
// --up and --fov take them, printed so that they read back as the same floats.
std::string describe_camera(const CameraChoice& choice);

// Frame `index` of `count` of a turntable: the camera turned about the
// vertical axis (+Y) through its look-at point by 360 degrees x index / count.
CameraChoice turntable_frame(const CameraChoice& start, uint32_t index, uint32_t count);

}  // namespace vkrt::cli
