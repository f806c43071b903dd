#include "test_support.hpp"

#include "render/bench_rays.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>

#include "render/camera_setup.hpp"
#include "render/cpu_render.hpp"

namespace vkrt::test {
namespace {
std::unique_ptr<Context> g_context;
}

Context& context() {
  if (!g_context) {
    ContextOptions options;
    options.validation = true;
    g_context = std::make_unique<Context>(options);
  }
  return *g_context;
}

std::unique_ptr<Context> g_context_without_addresses;

Context& context_without_addresses() {
  if (!g_context_without_addresses) {
    ContextOptions options;
    options.validation = true;
    options.device_addresses = false;
    g_context_without_addresses = std::make_unique<Context>(options);
  }
  return *g_context_without_addresses;
}

bool context_created() { return g_context != nullptr; }

void destroy_contexts() {
  g_context_without_addresses.reset();
  g_context.reset();
}

std::vector<std::string> take_all_validation_messages() {
  std::vector<std::string> out;
  for (Context* c : {g_context.get(), g_context_without_addresses.get()}) {
    if (!c) continue;
    auto m = c->instance().take_validation_messages();
    out.insert(out.end(), m.begin(), m.end());
  }
  return out;
}

std::string shared_scenes_dir() { return std::filesystem::weakly_canonical(VKRT_SHARED_SCENES).string(); }
bool shared_scenes_present() { return std::filesystem::exists(shared_scenes_dir() + "/manifest.json"); }
std::string source_dir() { return VKRT_SOURCE_DIR; }

std::vector<glm::vec3> random_triangles(uint32_t count, uint32_t seed, float size) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-1.0f, 1.0f), off(-size, size);
  std::vector<glm::vec3> out;
  out.reserve(3 * size_t(count));
  for (uint32_t i = 0; i < count; ++i) {
    glm::vec3 c(pos(rng), pos(rng), pos(rng));
    for (int k = 0; k < 3; ++k) out.push_back(c + glm::vec3(off(rng), off(rng), off(rng)));
  }
  return out;
}

std::vector<gpu::Ray> camera_rays(const Bounds& bounds, uint32_t width, uint32_t height) {
  return vkrt::camera_rays(make_render_params(frame_camera(bounds), width, height, {}, 0));
}

std::vector<gpu::Ray> random_rays(const Bounds& bounds, uint32_t count, uint32_t seed) {
  return vkrt::random_rays(bounds, count, seed);
}

}  // namespace vkrt::test

#include <fstream>

#include <nlohmann/json.hpp>

namespace vkrt::test {

std::vector<SharedScene> shared_scenes(uint32_t max_triangles) {
  std::vector<SharedScene> out;
  if (!shared_scenes_present()) return out;
  std::ifstream in(shared_scenes_dir() + "/manifest.json");
  nlohmann::json manifest = nlohmann::json::parse(in);
  for (const auto& entry : manifest) {
    SharedScene s;
    std::string folder = entry.at("folder"), file = entry.at("file");
    s.path = shared_scenes_dir() + "/" + folder + "/" + file;
    s.triangles = entry.at("scene_triangles");
    std::string raw = folder + "_" + file.substr(0, file.rfind('.'));
    for (char c : raw) s.name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    if (s.triangles <= max_triangles) out.push_back(s);
  }
  return out;
}

}  // namespace vkrt::test

namespace vkrt::test {

std::vector<SharedScene> shared_scenes_or_placeholder() {
  auto scenes = shared_scenes();
  if (scenes.empty()) scenes.push_back({"absent", "", 0});
  return scenes;
}

void PrintTo(const SharedScene& scene, std::ostream* os) { *os << scene.name; }

Bounds bounds_of(const std::vector<glm::vec3>& positions) {
  Bounds b;
  for (const auto& p : positions) b.grow(p);
  return b;
}

RunResult run_command(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string output;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof(buffer), pipe)) output.append(buffer, n);
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

RunResult run_vkrt(const std::string& args) { return run_command(std::string(VKRT_BINARY) + " " + args); }

RunResult run_vkrt_with_env(const std::string& env, const std::string& args) {
  return run_command("env " + env + " " + std::string(VKRT_BINARY) + " " + args);
}

RunResult run_vkrt_signalled(const std::string& signal, double seconds, const std::string& args) {
  return run_command("timeout --preserve-status -s " + signal + " " + std::to_string(seconds) + " " +
                     std::string(VKRT_BINARY) + " " + args);
}

const DisplayRunner& display_runner() {
  static const DisplayRunner runner = [] {
    DisplayRunner r;
    const char* x = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((x && *x) || (wayland && *wayland)) {
      r.available = true;
      return r;
    }
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) {
      r.why = "no DISPLAY or WAYLAND_DISPLAY and no xvfb-run (tools/setup installs xvfb and xauth)";
      return r;
    }
    r.available = true;
    r.prefix = "xvfb-run -a -n " + std::to_string(100 + getpid() % 800) + " -s '-screen 0 1280x1024x24 -nolisten tcp' ";
    return r;
  }();
  return runner;
}

RunResult run_vkrt_windowed(const std::string& args, const std::string& cwd) {
  std::string in = cwd.empty() ? "" : "cd '" + cwd + "' && ";
  return run_command(in + display_runner().prefix + std::string(VKRT_BINARY) + " " + args);
}

std::string temp_path(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("vkrt-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace vkrt::test
