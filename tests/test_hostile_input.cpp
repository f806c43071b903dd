// Issue 14, items 3, 8 and 9: hostile input and faults, through the real
// vkrt binary in a child process (fork + execve, its output on a pipe), with
// a wall-clock limit (a hang fails) and its peak resident memory measured
// (wait4's ru_maxrss).
//   HostileInput/*   every case of the corpus (hostile_corpus.hpp): an
//                    invalid file exits 1 with one error line naming the
//                    file and the problem and writes no image; a valid one
//                    renders; neither crashes, hangs or grows past a bound.
//   HostileImages    images whose headers declare more pixels than vkrt's
//                    limit (image/image_limits.hpp), and a PNG whose zlib
//                    stream inflates to 1 GiB: refused before decoding.
//   RenderLimits     --width/--height/--spp/--ao beyond their ranges, and
//                    renders and traces beyond the device memory budget:
//                    refused with the limit named, before any GPU work.
//   OutputFaults     a render into a read-only folder or onto a full disk
//                    (RLIMIT_FSIZE): non-zero, one message, no file left.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/ptrace.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include <gtest/gtest.h>

#include "hostile_corpus.hpp"
#include "image/image.hpp"
#include "io/binary_files.hpp"
#include "io/output_path.hpp"
#include "test_support.hpp"

extern char** environ;

namespace vkrt::test {
namespace {

namespace fs = std::filesystem;

// ---- a child process, measured ---------------------------------------------

struct ChildOptions {
  double timeout_s = 400;                  // then SIGKILL, and the result says so
  std::vector<std::string> env;            // NAME=VALUE added to (or replacing in) ours
  uint64_t file_size_limit = 0;            // RLIMIT_FSIZE (0: none), with SIGXFSZ ignored
  bool unprivileged = false;               // run as nobody (65534) when we are root
  std::string program = VKRT_BINARY;       // what runs, with `args`
};

struct ChildResult {
  bool exited = false;  // by exit(), not by a signal
  int exit_code = -1;
  int signal = 0;
  bool timed_out = false;
  std::string output;  // stdout and stderr
  double peak_mib = 0;  // ru_maxrss
  double seconds = 0;
};

std::ostream& operator<<(std::ostream& os, const ChildResult& r) {
  os << (r.timed_out ? "timed out; " : "") << (r.exited ? "exit " + std::to_string(r.exit_code)
                                                        : "signal " + std::to_string(r.signal))
     << ", peak " << r.peak_mib << " MiB, " << r.seconds << " s; output:\n"
     << r.output;
  return os;
}

// VmHWM of a process, MiB (0 when unreadable).
double vm_hwm_mib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // "VmHWM:   1234 kB"
  return 0;
}

// The peak is the child's own: traced (PTRACE_O_TRACEEXIT), it stops just
// before it exits and its VmHWM is read then. wait4's ru_maxrss would also
// count the pages the fork copied from this process before execve. Where
// tracing is refused, ru_maxrss stands in (an upper bound).
ChildResult run_child(const std::vector<std::string>& args, const ChildOptions& o = {}) {
  std::vector<std::string> argv_s = {o.program};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<std::string> env_s;
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e;
    bool replaced = false;
    for (const std::string& add : o.env) replaced = replaced || kv.substr(0, kv.find('=') + 1) == add.substr(0, add.find('=') + 1);
    if (!replaced) env_s.push_back(kv);
  }
  env_s.insert(env_s.end(), o.env.begin(), o.env.end());
  std::vector<char*> argv, envp;
  for (std::string& s : argv_s) argv.push_back(s.data());
  for (std::string& s : env_s) envp.push_back(s.data());
  argv.push_back(nullptr);
  envp.push_back(nullptr);

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return {};
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {  // only async-signal-safe calls until execve
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    if (o.file_size_limit) {
      signal(SIGXFSZ, SIG_IGN);
      rlimit limit{o.file_size_limit, o.file_size_limit};
      setrlimit(RLIMIT_FSIZE, &limit);
    }
    if (o.unprivileged && geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(126);
    ptrace(PTRACE_TRACEME, 0, nullptr, nullptr);  // may fail: then untraced
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  close(fds[1]);
  ChildResult r;
  bool traced = false, open = true, done = false;
  int status = 0;
  rusage usage{};
  char buffer[65536];
  while (!done) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!r.timed_out && elapsed > o.timeout_s) {
      r.timed_out = true;
      kill(pid, SIGKILL);
    }
    if (open) {
      pollfd p{fds[0], POLLIN, 0};
      if (poll(&p, 1, 20) > 0) {
        const ssize_t n = read(fds[0], buffer, sizeof buffer);
        if (n <= 0) open = false;
        else if (r.output.size() < (16u << 20)) r.output.append(buffer, size_t(n));
      }
    } else {
      usleep(20000);
    }
    // Stops of the traced child, and its end.
    for (pid_t w; !done && (w = wait4(pid, &status, WNOHANG, &usage)) == pid;) {
      if (!WIFSTOPPED(status)) {
        done = true;
        break;
      }
      int deliver = 0;
      if (status >> 8 == (SIGTRAP | (PTRACE_EVENT_EXIT << 8))) {
        r.peak_mib = vm_hwm_mib(pid);
      } else if (status >> 8 == (SIGTRAP | (PTRACE_EVENT_EXEC << 8))) {
        // a later execve (a wrapper starting its program): nothing to do
      } else if (!traced && WSTOPSIG(status) == SIGTRAP) {  // stopped at its first execve
        traced = true;
        const long options = PTRACE_O_TRACEEXIT | PTRACE_O_TRACEEXEC | PTRACE_O_EXITKILL;
        ptrace(PTRACE_SETOPTIONS, pid, nullptr, reinterpret_cast<void*>(options));
      } else {
        deliver = WSTOPSIG(status);  // a signal for the child: pass it on
      }
      ptrace(PTRACE_CONT, pid, nullptr, reinterpret_cast<void*>(long(deliver)));
    }
  }
  // What is left on the pipe (the child is gone; nothing else holds it).
  while (open) {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    if (r.output.size() < (16u << 20)) r.output.append(buffer, size_t(n));
  }
  close(fds[0]);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.exited = WIFEXITED(status);
  r.exit_code = r.exited ? WEXITSTATUS(status) : -1;
  r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  if (!traced || r.peak_mib == 0) r.peak_mib = double(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
  return r;
}

size_t count(const std::string& text, const std::string& word) {
  size_t n = 0;
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

// The folder's entries (names), for "nothing was left behind".
std::set<std::string> entries(const fs::path& folder) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) out.insert(e.path().filename().string());
  return out;
}

// A fresh, empty folder of this test process.
fs::path fresh_folder(const std::string& name) {
  const fs::path dir = temp_path(name);
  std::error_code ec;
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir;
}

// Peak resident memory bounds (ru_maxrss of the vkrt process). A refused
// file is refused while loading, before Vulkan starts: the process's own
// size and what the loader holds (measured 9 to 28 MiB). A valid file is
// rendered at 32 x 32 on lavapipe with the validation layers, whose shader
// compilation dominates (measured 350 to 450 MiB, the most without Mesa's
// shader cache).
constexpr double kRefusedPeakMiB = 64;
constexpr double kRenderedPeakMiB = 768;
// Wall-clock limits: a load that is refused takes well under a second; a
// render on a loaded 2-core machine up to a minute or two (lavapipe
// compiles the render shader).
constexpr double kRefusedTimeoutS = 60;
constexpr double kRenderedTimeoutS = 400;

// ---- the corpus ------------------------------------------------------------

TEST(HostileCorpus, CasesAreWellFormed) {
  const std::vector<HostileCase> corpus = hostile_corpus();
  ASSERT_GT(corpus.size(), 100u);
  std::set<std::string> names;
  size_t valid = 0;
  for (const HostileCase& c : corpus) {
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate " << c.name;
    for (char ch : c.name) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') << c.name;
    ASSERT_FALSE(c.files.empty()) << c.name;
    EXPECT_TRUE(c.valid || !c.error.empty()) << c.name;
    valid += c.valid;
  }
  EXPECT_GT(valid, 10u);
  // The same bytes every time (the fuzz seeds and the tests agree).
  const std::vector<HostileCase> again = hostile_corpus();
  for (size_t i = 0; i < corpus.size(); ++i) EXPECT_EQ(corpus[i].files[0].bytes, again[i].files[0].bytes);
}

class HostileInput : public ::testing::TestWithParam<HostileCase> {};

}  // namespace
void PrintTo(const HostileCase& c, std::ostream* os) { *os << c.name; }
namespace {

// Invalid: exit 1 (not a signal, not a hang), exactly one error line, which
// names the file and the problem, no image; valid: exit 0 and a 32 x 32
// image. Either way the peak memory stays under its bound.
TEST_P(HostileInput, RefusedOrRendered) {
  const HostileCase& c = GetParam();
  const fs::path folder = fresh_folder("hostile/" + c.name);
  write_hostile_case(c, folder);
  const std::string scene = (folder / c.files[0].path).string();
  const std::string image = (folder / "out.png").string();
  ChildOptions o;
  o.timeout_s = c.valid ? kRenderedTimeoutS : kRefusedTimeoutS;
  const ChildResult r = run_child({"render", scene, "--width", "32", "--height", "32", "--spp", "1", "-o", image}, o);
  std::printf("[ peak     ] %s: %.1f MiB in %.2f s\n", c.name.c_str(), r.peak_mib, r.seconds);
  RecordProperty("peak_mib", std::to_string(r.peak_mib));
  ASSERT_FALSE(r.timed_out) << r;
  ASSERT_TRUE(r.exited) << r;
  if (c.valid) {
    EXPECT_EQ(r.exit_code, 0) << r;
    ASSERT_TRUE(fs::exists(image)) << r;
    const Image out = read_png(image);
    EXPECT_EQ(out.width, 32u);
    EXPECT_EQ(out.height, 32u);
    if (!c.warning.empty()) EXPECT_NE(r.output.find(c.warning), std::string::npos) << "'" << c.warning << "' not in: " << r;
    EXPECT_LT(r.peak_mib, kRenderedPeakMiB) << r;
  } else {
    EXPECT_EQ(r.exit_code, 1) << r;
    EXPECT_EQ(count(r.output, "error: "), 1u) << r;
    const std::string line = "vkrt render: error: " + scene + ": ";
    EXPECT_NE(r.output.find(line), std::string::npos) << "no '" << line << "' in: " << r;
    const size_t at = r.output.find(line);
    const std::string message = at == std::string::npos ? r.output : r.output.substr(at, r.output.find('\n', at) - at);
    EXPECT_NE(message.find(c.error), std::string::npos) << "'" << c.error << "' not in: " << message;
    EXPECT_FALSE(fs::exists(image));
    EXPECT_EQ(r.output.find(" BVH on "), std::string::npos) << "GPU work before the refusal: " << r;
    EXPECT_LT(r.peak_mib, kRefusedPeakMiB) << r;
  }
  std::error_code ec;
  fs::remove_all(folder, ec);
}

// Building the corpus takes a fifth of a second; every process of the
// suite (one per ctest entry) registers the cases, so it is built only
// when the filter can select them: one naming no wildcard and no
// "Hostile" (how ctest runs every other entry) cannot.
std::vector<HostileCase> corpus_for_filter() {
#ifdef GTEST_FLAG_GET
  const std::string filter = GTEST_FLAG_GET(filter);
#else
  const std::string filter = ::testing::GTEST_FLAG(filter);
#endif
  const std::string positive = filter.substr(0, filter.find('-'));
  const bool wildcard = positive.empty() || positive.find_first_of("*?") != std::string::npos;
  if (!wildcard && positive.find("Hostile") == std::string::npos) return {};
  return hostile_corpus();
}

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(HostileInput);
INSTANTIATE_TEST_SUITE_P(Hostile, HostileInput, ::testing::ValuesIn(corpus_for_filter()),
                         [](const auto& info) { return info.param.name; });

// ---- images ------------------------------------------------------------------

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// The generator itself, on a small stream: a 1 x 37 RGBA image is 37 rows
// of a filter byte and 4 bytes, 185 zeros; the stream holds 1 + 258 (more
// than the image needs is allowed).
TEST(HostileImages, ZlibStreamOfTheTestDecodesToZeros) {
  const fs::path dir = fresh_folder("zlib");
  write_bytes(dir / "zeros.png", png_file(1, 37, zlib_zeros(259)));
  const Image image = read_png((dir / "zeros.png").string());
  ASSERT_EQ(image.width, 1u);
  ASSERT_EQ(image.height, 37u);
  for (const glm::vec4& p : image.pixels) EXPECT_EQ(p, glm::vec4(0.0f));
}

// `vkrt compare` of a hostile file and itself: refused, naming the file and
// the problem, within the refused bound.
void expect_compare_refused(const fs::path& file, const std::string& problem) {
  ChildOptions o;
  o.timeout_s = kRefusedTimeoutS;
  const ChildResult r = run_child({"compare", file.string(), file.string()}, o);
  std::printf("[ peak     ] compare %s: %.1f MiB in %.2f s\n", file.filename().c_str(), r.peak_mib, r.seconds);
  ASSERT_FALSE(r.timed_out) << r;
  ASSERT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.output.find(file.string() + ": "), std::string::npos) << r;
  EXPECT_NE(r.output.find(problem), std::string::npos) << "'" << problem << "' not in: " << r;
  EXPECT_LT(r.peak_mib, kRefusedPeakMiB) << r;
}

TEST(HostileImages, DeclaredSizesBeyondTheLimitAreRefusedBeforeDecoding) {
  const fs::path dir = fresh_folder("images");
  const std::string limit = "beyond vkrt's image limit (at most 16384 pixels a side and 134217728 pixels in all)";
  write_bytes(dir / "huge.png", png_file(100000, 100000, zlib_zeros(259)));
  expect_compare_refused(dir / "huge.png", "declares 100000x100000 pixels, " + limit);
  write_bytes(dir / "square.png", png_file(16384, 16384, zlib_zeros(259)));  // each side allowed, not the product
  expect_compare_refused(dir / "square.png", "declares 16384x16384 pixels");
  // A PFM's header: 65536 x 65536 RGB floats would be 48 GiB.
  write_bytes(dir / "huge.pfm", "PF\n65536 65536\n-1\n" + std::string(64, '\0'));
  expect_compare_refused(dir / "huge.pfm", "PFM declares 65536x65536 pixels, " + limit);
  // Within the limit, but not in the file: refused before the pixels are allocated.
  write_bytes(dir / "short.pfm", "PF\n16384 8192\n-1\n" + std::string(64, '\0'));
  expect_compare_refused(dir / "short.pfm", "truncated PFM: 16384x8192x3 floats need 1610612736 bytes");
  write_bytes(dir / "huge.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 100000\n" + std::string(64, '\0'));
  expect_compare_refused(dir / "huge.hdr", "Radiance HDR declares 100000x100000 pixels");
  // An EXR whose data window says 100000 x 100000: a real 4 x 4 file, its
  // dataWindow attribute (box2i: xmin ymin xmax ymax) rewritten.
  Image small{4, 4, std::vector<glm::vec4>(16, glm::vec4(0.5f))};
  write_exr((dir / "huge.exr").string(), small);
  std::ifstream in(dir / "huge.exr", std::ios::binary);
  std::string exr((std::istreambuf_iterator<char>(in)), {});
  const std::string attribute("dataWindow\0box2i\0", 17);
  const size_t at = exr.find(attribute);
  ASSERT_NE(at, std::string::npos);
  const int32_t box[4] = {0, 0, 99999, 99999};
  std::memcpy(&exr[at + attribute.size() + 4], box, sizeof box);
  write_bytes(dir / "huge.exr", exr);
  expect_compare_refused(dir / "huge.exr", "EXR declares 100000x100000 pixels");
}

// 1 GiB of zeros in 1 MB of PNG declaring one pixel: stb_image would grow
// its buffer to 2 GiB; the allocation limit stops it at its first MiB.
TEST(HostileImages, ZipBombPngStopsAtTheAllocationLimit) {
  const fs::path dir = fresh_folder("bomb");
  write_bytes(dir / "bomb.png", png_file(1, 1, zlib_zeros(uint64_t(1) << 30)));
  expect_compare_refused(dir / "bomb.png", "cannot read PNG: outofmem");
}

TEST(HostileImages, EnvironmentMapBeyondTheLimitIsRefused) {
  const fs::path dir = fresh_folder("env");
  write_bytes(dir / "huge.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 65536 +X 65536\n" + std::string(64, '\0'));
  const fs::path image = dir / "out.png";
  const ChildResult r = run_child({"render", "--env", (dir / "huge.hdr").string(), "--width", "8", "--height", "8",
                                   "--spp", "1", "-o", image.string()});
  ASSERT_TRUE(r.exited && !r.timed_out) << r;
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.output.find((dir / "huge.hdr").string() + ": Radiance HDR declares 65536x65536 pixels"), std::string::npos)
      << r;
  EXPECT_FALSE(fs::exists(image));
}

// ---- render sizes and device memory --------------------------------------------

// `vkrt render ARGS` is refused with `message`, before any GPU work (no BVH
// built) and without an image.
void expect_render_refused(std::vector<std::string> args, const std::string& message, const ChildOptions& o = {}) {
  const fs::path dir = fresh_folder("limits");
  const fs::path image = dir / "out.png";
  args.insert(args.begin(), "render");
  args.insert(args.end(), {"-o", image.string()});
  const ChildResult r = run_child(args, o);
  ASSERT_TRUE(r.exited && !r.timed_out) << r;
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_EQ(count(r.output, "error: "), 1u) << r;
  EXPECT_NE(r.output.find(message), std::string::npos) << "'" << message << "' not in: " << r;
  EXPECT_EQ(r.output.find(" BVH on "), std::string::npos) << "GPU work before the refusal: " << r;
  EXPECT_TRUE(entries(dir).empty()) << r;
}

TEST(RenderLimits, OptionsBeyondTheirRangesAreRefusedWithTheRange) {
  expect_render_refused({"--width", "16385"}, "option --width must be an integer in [1, 16384], got '16385'");
  expect_render_refused({"--height", "0"}, "option --height must be an integer in [1, 16384], got '0'");
  expect_render_refused({"--width", "99999999999999999999"}, "option --width must be an integer in [1, 16384]");
  expect_render_refused({"--spp", "1048577"}, "option --spp must be an integer in [1, 1048576], got '1048577'");
  expect_render_refused({"--ao", "1025"}, "option --ao must be an integer in [0, 1024], got '1025'");
  expect_render_refused({"--ao", "-1"}, "option --ao must be an integer in [0, 1024]");
}

TEST(RenderLimits, RenderBeyondTheDeviceMemoryBudgetIsRefusedBeforeGpuWork) {
  // 1024 x 1024: 20 MiB of render target (68 with AOVs) against 4 MB.
  ChildOptions budget;
  budget.env = {"VKRT_DEVICE_MEMORY_BUDGET=4000000"};
  expect_render_refused({"--width", "1024", "--height", "1024"}, "a 1024x1024 render needs 20.0 MiB (", budget);
  expect_render_refused({"--width", "1024", "--height", "1024"},
                        "of device memory (20.0 MiB for the image, 0.0 MiB for 32 triangles and their BVH); ", budget);
  expect_render_refused({"--width", "1024", "--height", "1024"}, "3.8 MiB (4000000 bytes) (VKRT_DEVICE_MEMORY_BUDGET)",
                        budget);
  expect_render_refused({"--width", "512", "--height", "512", "--aov", "depth"}, "for the image and its AOVs", budget);
  // Within the budget it renders.
  const fs::path dir = fresh_folder("within");
  const ChildResult r = run_child({"render", "--width", "64", "--height", "64", "--spp", "1", "-o",
                                   (dir / "out.png").string()}, budget);
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(fs::exists(dir / "out.png"));
}

TEST(RenderLimits, TraceBeyondTheDeviceMemoryBudgetIsRefusedBeforeGpuWork) {
  const fs::path dir = fresh_folder("trace");
  const std::vector<gpu::Ray> rays(200000, gpu::Ray{glm::vec4(0, 0, -1, 0), glm::vec4(0, 0, 1, 1e30f)});
  write_rays((dir / "rays.bin").string(), rays);
  ChildOptions budget;
  budget.env = {"VKRT_DEVICE_MEMORY_BUDGET=4000000"};
  const std::string scene = source_dir() + "/scenes/cornell_box.gltf";
  const ChildResult r = run_child({"trace", scene, "--rays", (dir / "rays.bin").string(), "--hits",
                                   (dir / "hits.bin").string()}, budget);
  ASSERT_TRUE(r.exited && !r.timed_out) << r;
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.output.find(scene + ": tracing 200000 rays needs 9.2 MiB ("), std::string::npos) << r;
  EXPECT_NE(r.output.find("9.2 MiB for the rays and hits"),
            std::string::npos)
      << r;
  EXPECT_FALSE(fs::exists(dir / "hits.bin"));
}

// ---- output faults -------------------------------------------------------------

TEST(OutputFaults, ReadOnlyFolderFailsBeforeWorkAndLeavesNothing) {
  const fs::path dir = fresh_folder("readonly");
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                           fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  const fs::path image = dir / "out.png";
  ChildOptions o;
  o.unprivileged = true;  // root writes anywhere: run as nobody
  const ChildResult r = run_child({"render", "--width", "16", "--height", "16", "--spp", "1", "-o", image.string()}, o);
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add);
  ASSERT_TRUE(r.exited && !r.timed_out) << r;
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_NE(r.output.find("error: cannot write " + image.string() + ": Permission denied"), std::string::npos) << r;
  EXPECT_EQ(r.output.find("loaded"), std::string::npos) << "work before the refusal: " << r;
  EXPECT_TRUE(entries(dir).empty()) << r;
}

// A disk that fills while a file is written, in a forked child of this
// process (no Vulkan there) with RLIMIT_FSIZE of 4 KiB and SIGXFSZ ignored,
// so that a write past it fails with EFBIG as it would with ENOSPC on a full
// disk: every writer throws "cannot write PATH: File too large" and leaves
// neither the file nor its temporary. (vkrt render itself cannot run under
// RLIMIT_FSIZE on lavapipe, whose device memory is in memfd files: the next
// test fills a small filesystem instead.)
TEST(OutputFaults, WritersOnAFullDiskLeaveNothing) {
  Image image{64, 64, {}};
  for (uint32_t i = 0; i < 64 * 64; ++i)  // noise: the PNG does not compress below the limit
    image.pixels.push_back(glm::vec4(float((i * 2654435761u) >> 24) / 255.0f, float((i * 40503u) & 255) / 255.0f,
                                     float((i * 97u) % 251) / 251.0f, 1.0f));
  std::vector<uint32_t> rgba8(64 * 64);
  for (uint32_t i = 0; i < rgba8.size(); ++i) rgba8[i] = i * 2654435761u;
  std::vector<ExrChannel> channels = {{"R", std::vector<float>(64 * 64, 0.5f)}, {"depth.Y", std::vector<float>(64 * 64)}};
  for (uint32_t i = 0; i < 64 * 64; ++i) channels[1].values[i] = float(i) * 1.37f;
  const std::vector<gpu::Ray> rays(1000, gpu::Ray{glm::vec4(1, 2, 3, 0), glm::vec4(0, 0, 1, 1e30f)});
  const std::string text(10000, 'x');
  const std::vector<std::pair<std::string, std::function<void(const std::string&)>>> writers = {
      {"png", [&](const std::string& p) { write_image(p + ".png", image); }},
      {"png_rgba8", [&](const std::string& p) { write_png_rgba8(p + ".png", 64, 64, rgba8); }},
      {"exr", [&](const std::string& p) { write_image(p + ".exr", image); }},
      {"exr_channels", [&](const std::string& p) { write_exr_channels(p + ".exr", 64, 64, channels); }},
      {"pfm", [&](const std::string& p) { write_image(p + ".pfm", image); }},
      {"text", [&](const std::string& p) { write_text_file(p + ".json", text); }},
      {"rays", [&](const std::string& p) { write_rays(p + ".rays", rays); }}};
  for (const auto& [name, write] : writers) {
    const fs::path dir = fresh_folder("full_" + name);
    const std::string stem = (dir / "out").string();
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t pid = fork();
    if (pid == 0) {
      close(fds[0]);
      signal(SIGXFSZ, SIG_IGN);
      rlimit limit{4096, 4096};
      setrlimit(RLIMIT_FSIZE, &limit);
      int code = 0;
      try {
        write(stem);
      } catch (const std::exception& e) {
        const std::string m = e.what();
        (void)!::write(fds[1], m.data(), m.size());
        code = 1;
      }
      _exit(code);
    }
    close(fds[1]);
    std::string message;
    char buffer[4096];
    for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) message.append(buffer, size_t(n));
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << name << ": status " << status;
    EXPECT_EQ(WEXITSTATUS(status), 1) << name << " wrote past the limit without an error";
    EXPECT_EQ(message.rfind("cannot write " + stem + ".", 0), 0u) << name << ": " << message;
    EXPECT_NE(message.find(": File too large"), std::string::npos) << name << ": " << message;
    EXPECT_TRUE(entries(dir).empty()) << name << ": left " << *entries(dir).begin();
    // Without the limit the same write makes a file larger than it.
    write(stem);
    ASSERT_EQ(entries(dir).size(), 1u) << name;
    EXPECT_GT(fs::file_size(dir / *entries(dir).begin()), 4096u) << name;
  }
}

// The command line on a full disk, where no GPU is needed: exit 1, one
// error line naming the file and the system's reason, nothing left.
TEST(OutputFaults, ExportOnAFullDiskLeavesNothing) {
  const fs::path dir = fresh_folder("full_export");
  const fs::path out = dir / "triangles.bin";  // 20000 triangles: 720000 bytes
  ChildOptions o;
  o.file_size_limit = 65536;
  const ChildResult r = run_child({"export-triangles", "procedural:spheres:20000", out.string()}, o);
  ASSERT_TRUE(r.exited && !r.timed_out) << r;
  EXPECT_EQ(r.exit_code, 1) << r;
  EXPECT_EQ(count(r.output, "error: "), 1u) << r;
  EXPECT_NE(r.output.find("vkrt export-triangles: error: cannot write " + out.string() + ": File too large"),
            std::string::npos)
      << r;
  EXPECT_TRUE(entries(dir).empty()) << r;
}

// vkrt render onto a 64 KiB filesystem (a tmpfs mounted in a mount
// namespace of its own, so nothing outlives the child; skipped where that
// needs privileges this process lacks): the image does not fit, the
// render exits 1 naming it with ENOSPC, and the filesystem is left empty.
TEST(OutputFaults, RenderOntoAFullFilesystemLeavesNothing) {
  for (const std::string ext : {".png", ".exr", ".pfm"}) {
    const fs::path dir = fresh_folder("full_render" + ext);
    const std::string image = (dir / ("out" + ext)).string();
    const std::string script =
        "mount -t tmpfs -o size=64k tmpfs \"$0\" || exit 99; \"$1\" render --width 256 --height 256 --spp 1 -o "
        "\"$2\"; rc=$?; echo \"left: [$(ls -A \"$0\")]\"; exit $rc";
    ChildOptions o;
    o.program = "/usr/bin/unshare";
    const ChildResult r = run_child({"--mount", "sh", "-c", script, dir.string(), VKRT_BINARY, image}, o);
    if (!r.exited || r.exit_code == 99 || r.output.find("unshare failed") != std::string::npos ||
        r.output.find("unshare: ") != std::string::npos)
      GTEST_SKIP() << "cannot mount a small filesystem here (unshare --mount and mount -t tmpfs need "
                      "CAP_SYS_ADMIN): "
                   << r;
    EXPECT_EQ(r.exit_code, 1) << ext << ": " << r;
    EXPECT_NE(r.output.find("vkrt render: error: cannot write " + image + ": No space left on device"),
              std::string::npos)
        << ext << ": " << r;
    EXPECT_NE(r.output.find("left: []"), std::string::npos) << ext << ": " << r;
  }
}

}  // namespace
}  // namespace vkrt::test
