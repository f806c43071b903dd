// libFuzzer target: the OBJ and PLY loaders (scene/mesh_files.hpp), which
// read files: an input starting "ply" is a .ply, anything else an .obj. The
// file lies alone in its folder, so an OBJ's mtllib or map_Kd names a
// missing file (a warning). A scene that loads is checked and made into
// shading data (scene_invariants.hpp).
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_input_file.hpp"
#include "scene/mesh_files.hpp"
#include "scene_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static vkrt::fuzz::InputFile file;
  const bool ply = size >= 3 && std::memcmp(data, "ply", 3) == 0;
  const std::string path = file.write(data, size, ply ? ".ply" : ".obj");
  vkrt::fuzz::load_and_check([&] { return ply ? vkrt::load_ply(path) : vkrt::load_obj(path); });
  return 0;
}
