#include "cli/camera_options.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "check.hpp"
#include "render/camera_setup.hpp"
#include "scene/load_scene.hpp"

namespace vkrt::cli {

namespace {

constexpr double PI = 3.14159265358979323846;

glm::vec3 parse_vec3(const std::string& option, const std::string& value) {
  float x = 0, y = 0, z = 0;
  char rest = 0;
  if (std::sscanf(value.c_str(), "%f,%f,%f%c", &x, &y, &z, &rest) != 3 || !std::isfinite(x) || !std::isfinite(y) ||
      !std::isfinite(z))
    throw Error("option " + option + " must be X,Y,Z with three finite numbers, got '" + value + "'");
  return {x, y, z};
}

// Degrees to radians through double, so that the printed degrees read back
// as the same float radians.
float radians_of(double degrees) { return float(degrees * PI / 180.0); }
double degrees_of(float radians) { return double(radians) * 180.0 / PI; }

std::string list_cameras(const Scene& scene) {
  if (scene.cameras.empty()) return "the file has no cameras";
  std::string out = "the file's cameras:";
  for (size_t i = 0; i < scene.cameras.size(); ++i)
    out += " " + std::to_string(i) + (scene.cameras[i].name.empty() ? "" : " '" + scene.cameras[i].name + "'");
  return out;
}

size_t find_camera(const Scene& scene, const std::string& which) {
  bool digits = !which.empty() && which.find_first_not_of("0123456789") == std::string::npos;
  if (digits) {
    size_t i = std::strtoull(which.c_str(), nullptr, 10);
    if (i < scene.cameras.size()) return i;
  } else {
    for (size_t i = 0; i < scene.cameras.size(); ++i)
      if (scene.cameras[i].name == which) return i;
  }
  throw Error("--camera " + which + ": no such camera (" + list_cameras(scene) + "; or auto)");
}

}  // namespace

std::vector<Option> camera_option_group() {
  return {{"--camera", "N|NAME|auto", "the file's camera N (from 0) or the one named NAME, or automatic framing",
           "the file's first camera, else auto"},
          {"--eye", "X,Y,Z", "camera position, scene units (replaces the chosen camera's)", "the chosen camera's"},
          {"--look-at", "X,Y,Z", "the point the camera looks at", "the chosen camera's"},
          {"--up", "X,Y,Z", "the camera's up direction (made orthogonal to the view)", "the chosen camera's"},
          {"--fov", "DEG", "vertical field of view, degrees, in (0, 180)",
           "the file camera's, else " + std::to_string(int(std::lround(degrees_of(DEFAULT_YFOV))))}};
}

void check_camera_options(const Args& args) {
  for (const char* v : {"--eye", "--look-at", "--up"})
    if (auto value = args.value(v)) parse_vec3(v, *value);
  if (auto v = args.value("--fov")) {
    char* end = nullptr;
    double deg = std::strtod(v->c_str(), &end);
    if (v->empty() || *end || !(deg > 0.0 && deg < 180.0))
      throw Error("option --fov must be a number of degrees in (0, 180), got '" + *v + "'");
  }
  if (auto c = args.value("--camera"))
    if (c->empty()) throw Error("option --camera needs N, NAME or auto");
}

CameraChoice choose_camera(const Args& args, const Scene& scene, uint32_t width, uint32_t height) {
  std::optional<float> yfov;
  if (auto v = args.value("--fov")) {
    char* end = nullptr;
    double deg = std::strtod(v->c_str(), &end);
    if (v->empty() || *end || !(deg > 0.0 && deg < 180.0))
      throw Error("option --fov must be a number of degrees in (0, 180), got '" + *v + "'");
    yfov = radians_of(deg);
  }
  const std::string which = args.value_or("--camera", "");
  const Bounds bounds = world_bounds(scene);
  const glm::vec3 centre = bounds.empty() ? glm::vec3(0.0f) : bounds.centre();
  CameraChoice c;
  glm::vec3 up_given;
  if (which == "auto" || (which.empty() && scene.cameras.empty())) {
    std::vector<glm::vec3> corners;
    c.camera = auto_camera(bounds, framing_points(scene, corners), yfov.value_or(DEFAULT_YFOV),
                           float(width) / float(std::max(height, 1u)));
    c.look_at = centre;
    up_given = glm::vec3(0.0f, 1.0f, 0.0f);  // what auto_camera gives look_at_camera
    c.source = "automatic framing";
  } else {
    size_t i = which.empty() ? 0 : find_camera(scene, which);
    c.camera = scene.cameras[i].camera;
    if (yfov) c.camera.yfov = *yfov;
    // It looks at the point of its view ray nearest the scene's centre, or
    // a scene diagonal ahead when the centre is behind it.
    float diagonal = bounds.empty() ? 1.0f : std::max(glm::length(bounds.extent()), 1e-6f);
    float along = glm::dot(centre - c.camera.position, c.camera.forward);
    c.look_at = c.camera.position + c.camera.forward * (along > 1e-3f * diagonal ? along : diagonal);
    up_given = c.camera.up;
    c.source = "file camera " + std::to_string(i) +
               (scene.cameras[i].name.empty() ? "" : " '" + scene.cameras[i].name + "'");
  }
  auto eye = args.value("--eye"), look = args.value("--look-at"), up = args.value("--up");
  if (eye || look || up) {
    glm::vec3 e = eye ? parse_vec3("--eye", *eye) : c.camera.position;
    glm::vec3 l = look ? parse_vec3("--look-at", *look) : c.look_at;
    glm::vec3 u = up ? parse_vec3("--up", *up) : up_given;
    try {
      c.camera = look_at_camera(e, l, u, c.camera.yfov);
    } catch (const Error& error) {
      throw Error(std::string("--eye/--look-at/--up: ") + error.what());
    }
    c.look_at = l;
    up_given = u;
    c.source += std::string(", then") + (eye ? " --eye" : "") + (look ? " --look-at" : "") + (up ? " --up" : "");
  }
  c.up = up_given;
  return c;
}

namespace {

// The shortest decimal that reads back (strtof) as x, and 0 for -0.
std::string shortest(float x) {
  if (x == 0.0f) return "0";
  char text[32];
  for (int digits = 1; digits <= 9; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, double(x));
    if (std::strtof(text, nullptr) == x) break;
  }
  return text;
}

// The shortest degrees that --fov turns back into these radians.
std::string shortest_degrees(float radians) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, degrees_of(radians));
    if (radians_of(std::strtod(text, nullptr)) == radians) break;
  }
  return text;
}

std::string triple(const glm::vec3& v) { return shortest(v.x) + "," + shortest(v.y) + "," + shortest(v.z); }

}  // namespace

std::string describe_camera(const CameraChoice& c) {
  return "eye " + triple(c.camera.position) + " look-at " + triple(c.look_at) + " up " + triple(c.up) + " fov " +
         shortest_degrees(c.camera.yfov);
}

CameraChoice turntable_frame(const CameraChoice& start, uint32_t index, uint32_t count) {
  if (index == 0 || count == 0) return start;
  double angle = 2.0 * PI * double(index) / double(count);
  float cs = float(std::cos(angle)), sn = float(std::sin(angle));
  auto turn = [&](glm::vec3 v) { return glm::vec3(cs * v.x + sn * v.z, v.y, cs * v.z - sn * v.x); };
  CameraChoice c = start;
  glm::vec3 eye = start.look_at + turn(start.camera.position - start.look_at);
  c.up = turn(start.up);
  c.camera = look_at_camera(eye, start.look_at, c.up, start.camera.yfov);
  c.source = start.source + ", turntable frame " + std::to_string(index + 1) + " of " + std::to_string(count);
  return c;
}

}  // namespace vkrt::cli
