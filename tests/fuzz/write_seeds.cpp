// vkrt_fuzz_seeds OUT: the seed corpus of every fuzz target, one folder
// each under OUT (OUT/gltf, OUT/texture, OUT/image, OUT/mesh), written anew
// (tools/fuzz runs it before fuzzing). The seeds are what the tests already
// make: the scene file of every hostile-input case (tests/hostile_corpus.hpp)
// by its format, the project's scenes, the small shared scenes when present,
// images written by vkrt's own writers (and by stb_image_write in the
// formats stb_image also reads), and the default scene as OBJ and PLY.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <stb_image_write.h>

#include "check.hpp"
#include "image/image.hpp"
#include "io/output_path.hpp"
#include "scene/default_scene.hpp"
#include "deforming_doc.hpp"
#include "hostile_corpus.hpp"
#include "textured_glb.hpp"

namespace fs = std::filesystem;

namespace vkrt::fuzz {
namespace {

// Seeds larger than this are left out: libFuzzer mutates small inputs
// faster, and tools/fuzz caps the input length (-max_len) at this.
constexpr size_t MAX_SEED_BYTES = 128 * 1024;

std::string read_bytes(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  CHECK_MSG(f, "cannot read " + path.string());
  return std::string((std::istreambuf_iterator<char>(f)), {});
}

class Corpus {
 public:
  explicit Corpus(fs::path root) : root_(std::move(root)) {}

  void add(const std::string& target, const std::string& name, const std::string& bytes) {
    if (bytes.size() > MAX_SEED_BYTES) return;
    const fs::path folder = root_ / target;
    fs::create_directories(folder);
    std::ofstream(folder / name, std::ios::binary) << bytes;
    ++count_[target];
  }
  void report() const {
    for (const auto& [target, n] : count_) std::printf("  %-8s %3d seeds in %s\n", target.c_str(), n, (root_ / target).c_str());
  }

 private:
  fs::path root_;
  std::map<std::string, int> count_;
};

// stb_image_write's output in memory.
template <class Write>
std::string stb_bytes(Write write) {
  std::string out;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
  };
  CHECK(write(+append, &out) != 0);
  return out;
}

// A w x h RGBA8 gradient with some transparency.
std::vector<uint8_t> gradient(int w, int h) {
  std::vector<uint8_t> p(size_t(w) * size_t(h) * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* q = &p[(size_t(y) * size_t(w) + size_t(x)) * 4];
      q[0] = uint8_t(255 * x / std::max(1, w - 1)), q[1] = uint8_t(255 * y / std::max(1, h - 1));
      q[2] = uint8_t(37 * (x + y)), q[3] = uint8_t((x + y) % 3 == 0 ? 128 : 255);
    }
  return p;
}

// Encoded images in the formats stb_image decodes (textures, and read_png).
std::vector<std::pair<std::string, std::string>> encoded_images() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& size_wh : std::vector<std::pair<int, int>>{{1, 1}, {5, 3}, {16, 9}}) {
    const int w = size_wh.first, h = size_wh.second;  // not a structured binding: clang 14 cannot capture those
    const std::vector<uint8_t> rgba = gradient(w, h);
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    for (int comp : {1, 2, 3, 4})
      out.emplace_back("png" + std::to_string(comp) + "_" + size, stb_bytes([&](auto f, void* c) {
                         std::vector<uint8_t> p;
                         for (size_t i = 0; i < rgba.size(); i += 4) p.insert(p.end(), &rgba[i], &rgba[i] + comp);
                         return stbi_write_png_to_func(f, c, w, h, comp, p.data(), w * comp);
                       }));
    out.emplace_back("jpg_" + size,
                     stb_bytes([&](auto f, void* c) { return stbi_write_jpg_to_func(f, c, w, h, 4, rgba.data(), 80); }));
    out.emplace_back("bmp_" + size, stb_bytes([&](auto f, void* c) { return stbi_write_bmp_to_func(f, c, w, h, 4, rgba.data()); }));
    out.emplace_back("tga_" + size, stb_bytes([&](auto f, void* c) { return stbi_write_tga_to_func(f, c, w, h, 4, rgba.data()); }));
  }
  return out;
}

// A w x h linear image with values beyond 1, for the float formats.
Image float_image(uint32_t w, uint32_t h) {
  Image image{w, h, std::vector<glm::vec4>(size_t(w) * h)};
  for (size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = glm::vec4(float(i) * 0.37f, 1.0f / float(i + 1), float(i % 7) * 3.0f, float(i % 2));
  return image;
}

// Written by vkrt's writers (through a file, as they take paths).
std::string written(const std::string& path, const std::function<void(const std::string&)>& write) {
  write(path);
  std::string bytes = read_bytes(path);
  fs::remove(path);
  return bytes;
}

void image_seeds(Corpus& corpus, const fs::path& scratch) {
  for (const auto& size_wh : std::vector<std::pair<uint32_t, uint32_t>>{{1, 1}, {5, 3}, {17, 16}}) {
    const uint32_t w = size_wh.first, h = size_wh.second;
    const Image image = float_image(w, h);
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    for (const char* ext : {".png", ".pfm", ".exr"})
      corpus.add("image", std::string(ext + 1) + "_" + size,
                 written((scratch / (std::string("seed") + ext)).string(), [&](const std::string& p) { write_image(p, image); }));
    corpus.add("image", "exr_layers_" + size, written((scratch / "seed.exr").string(), [&](const std::string& p) {
                 write_exr_channels(p, w, h, {{"R", std::vector<float>(size_t(w) * h, 1.0f)},
                                              {"depth.Z", std::vector<float>(size_t(w) * h, 2.5f)}});
               }));
    std::vector<float> rgb;
    for (const glm::vec4& p : image.pixels) rgb.insert(rgb.end(), {p.x, p.y, p.z});
    // stb_image_write's .hdr: run-length scanlines from width 8 on, flat below.
    corpus.add("image", "hdr_" + size, stb_bytes([&](auto f, void* c) {
                 return stbi_write_hdr_to_func(f, c, int(w), int(h), 3, rgb.data());
               }));
  }
  corpus.add("image", "hdr_rle_12x2", stb_bytes([&](auto f, void* c) {
               std::vector<float> rgb(12 * 2 * 3, 0.5f);
               return stbi_write_hdr_to_func(f, c, 12, 2, 3, rgb.data());
             }));
  const float grey[2] = {0.25f, 4.0f};
  corpus.add("image", "pfm_grey_2x1", "Pf\n2 1\n-1.0\n" + std::string(reinterpret_cast<const char*>(grey), 8));
  corpus.add("image", "pfm_big_endian_1x1", std::string("PF\n1 1\n1.0\n") + std::string("\x3f\x80\x00\x00\x40\x00\x00\x00\x00\x00\x00\x00", 12));
  for (const auto& [name, bytes] : encoded_images()) corpus.add("image", name, bytes);
}

void texture_seeds(Corpus& corpus) {
  for (const auto& [name, bytes] : encoded_images()) corpus.add("texture", name, bytes);
}

std::string g9(float v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", double(v));
  return b;
}

// The default scene as OBJ (with normals and a material library) and PLY.
void mesh_seeds(Corpus& corpus) {
  const Scene s = load_default_scene();
  std::string obj = "mtllib box.mtl\no box\nusemtl white\n";
  for (const glm::vec3& p : s.positions) obj += "v " + g9(p.x) + " " + g9(p.y) + " " + g9(p.z) + "\n";
  obj += "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 1 0\n";
  for (uint32_t t = 0; t < s.triangle_count(); ++t)
    obj += "f " + std::to_string(3 * t + 1) + "/1/1 " + std::to_string(3 * t + 2) + "/2/1 " + std::to_string(3 * t + 3) + "/3/1\n";
  obj += "f -1 -2 -3 -4\nl 1 2\np 3\n";
  corpus.add("mesh", "box.obj", obj);
  corpus.add("mesh", "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n");
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    const bool ascii = std::string(format) == "ascii", big = std::string(format) == "binary_big_endian";
    std::string ply = std::string("ply\nformat ") + format + " 1.0\nelement vertex " + std::to_string(s.positions.size()) +
                      "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar q\nelement face " +
                      std::to_string(s.triangle_count()) + "\nproperty list uchar int vertex_indices\nend_header\n";
    auto put = [&](auto v) {
      char b[sizeof v];
      std::memcpy(b, &v, sizeof v);
      if (big) std::reverse(b, b + sizeof v);
      ply.append(b, sizeof v);
    };
    for (const glm::vec3& p : s.positions) {
      if (ascii) ply += g9(p.x) + " " + g9(p.y) + " " + g9(p.z) + " 7\n";
      else put(p.x), put(p.y), put(p.z), put(uint8_t(7));
    }
    for (uint32_t t = 0; t < s.triangle_count(); ++t) {
      if (ascii) ply += "3 " + std::to_string(3 * t) + " " + std::to_string(3 * t + 1) + " " + std::to_string(3 * t + 2) + "\n";
      else put(uint8_t(3)), put(int32_t(3 * t)), put(int32_t(3 * t + 1)), put(int32_t(3 * t + 2));
    }
    corpus.add("mesh", std::string("box_") + format + ".ply", ply);
  }
}

void gltf_seeds(Corpus& corpus, const fs::path& source_dir, const fs::path& shared_scenes) {
  for (const auto& e : fs::directory_iterator(source_dir / "scenes"))
    if (const std::string ext = lowercase_extension(e.path().string()); ext == ".gltf" || ext == ".glb")
      corpus.add("gltf", e.path().filename().string(), read_bytes(e.path()));
  std::error_code ec;
  if (fs::is_directory(shared_scenes, ec))
    for (const auto& e : fs::recursive_directory_iterator(shared_scenes, ec))
      if (lowercase_extension(e.path().string()) == ".glb" && e.file_size(ec) <= MAX_SEED_BYTES)
        corpus.add("gltf", "shared_" + e.path().filename().string(), read_bytes(e.path()));
  for (const auto& [name, bytes] : encoded_images())
    if (name.rfind("png4_", 0) == 0 || name.rfind("jpg_", 0) == 0)
      corpus.add("gltf", "textured_" + name + ".glb", textured_glb(bytes));
  // Skins, morph targets, a mirrored instance and every interpolation (the animation tests' scene).
  loader_test::DeformingDoc deforming;
  deforming.n = 4;
  corpus.add("gltf", "deforming.gltf", deforming.text());
}

// The test data in the formats the image readers take, and the inputs that
// once crashed a target (tests/data/fuzz-regressions/TARGET), to its target.
void test_data_seeds(Corpus& corpus, const fs::path& source_dir) {
  for (const auto& e : fs::directory_iterator(source_dir / "tests/data/flip"))
    if (lowercase_extension(e.path().string()) == ".png") corpus.add("image", "flip_" + e.path().filename().string(), read_bytes(e.path()));
  std::error_code ec;
  for (const auto& target : fs::directory_iterator(source_dir / "tests/data/fuzz-regressions", ec))
    for (const auto& e : fs::directory_iterator(target.path()))
      corpus.add(target.path().filename().string(), "regression_" + e.path().filename().string(), read_bytes(e.path()));
}

// Each hostile case's scene file goes to the target of its format, and its
// other files that are images to the image and texture targets.
void hostile_seeds(Corpus& corpus) {
  for (const test::HostileCase& c : test::hostile_corpus()) {
    for (size_t i = 0; i < c.files.size(); ++i) {
      const test::HostileFile& f = c.files[i];
      const std::string ext = lowercase_extension(f.path), name = "hostile_" + c.name + "_" + std::to_string(i) + ext;
      if (i == 0 && (ext == ".gltf" || ext == ".glb")) corpus.add("gltf", name, f.bytes);
      if (i == 0 && (ext == ".obj" || ext == ".ply")) corpus.add("mesh", name, f.bytes);
      if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") corpus.add("texture", name, f.bytes);
      if (ext == ".png" || ext == ".pfm" || ext == ".exr" || ext == ".hdr") corpus.add("image", name, f.bytes);
    }
  }
}

}  // namespace
}  // namespace vkrt::fuzz

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: vkrt_fuzz_seeds OUT_FOLDER\n");
    return 2;
  }
  try {
    const fs::path root = argv[1];
    fs::remove_all(root);
    fs::create_directories(root);
    vkrt::fuzz::Corpus corpus(root);
    vkrt::fuzz::gltf_seeds(corpus, VKRT_SOURCE_DIR, VKRT_SHARED_SCENES);
    vkrt::fuzz::texture_seeds(corpus);
    vkrt::fuzz::image_seeds(corpus, root);
    vkrt::fuzz::mesh_seeds(corpus);
    vkrt::fuzz::test_data_seeds(corpus, VKRT_SOURCE_DIR);
    vkrt::fuzz::hostile_seeds(corpus);
    std::printf("vkrt_fuzz_seeds:\n");
    corpus.report();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vkrt_fuzz_seeds: %s\n", e.what());
    return 1;
  }
}
