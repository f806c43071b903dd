// The command line as a user meets it (issue 11): help per command, the
// parser against the help, --version, --opt=value, --quiet, output paths,
// extensions, and the camera flags and automatic framing.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "check.hpp"
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "image/image.hpp"
#include "io/binary_files.hpp"
#include "ref/brute_force.hpp"
#include "render/bench_rays.hpp"
#include "render/camera_setup.hpp"
#include "render/render_settings.hpp"
#include "render/view_mode_image.hpp"
#include "colour_scale.h"
#include "display_push.h"
#include "scene/load_scene.hpp"
#include "test_support.hpp"
#include "util/nearest_name.hpp"

namespace vkrt {
namespace {

using test::RunResult;
using test::run_vkrt;
using test::temp_path;

// The option names a help text lists: each line's first word when it
// starts with "-" after two spaces.
std::set<std::string> listed_options(const std::string& help) {
  std::set<std::string> out;
  std::regex line(R"(^  (-[-a-zA-Z0-9]+))");
  std::istringstream in(help);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_search(l, m, line)) out.insert(m[1]);
  }
  return out;
}

cli::Args parse(const cli::Command& c, std::vector<std::string> words) {
  words.insert(words.begin(), {"vkrt", c.name});
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  return cli::Args(int(argv.size()), argv.data(), 2, c);
}

// Each command's --help, -h and `vkrt help CMD` print the same text, and it
// lists exactly the options its parser accepts: every listed option parses
// (in both --opt VALUE and --opt=VALUE forms), an unlisted one does not.
TEST(CliHelp, EveryCommandListsExactlyWhatItsParserAccepts) {
  const std::vector<cli::Command> commands = cli::all_commands();
  RunResult list = run_vkrt("help");
  ASSERT_EQ(list.exit_code, 0) << list.output;
  size_t at = 0;
  for (const cli::Command& c : commands) {
    SCOPED_TRACE(c.name);
    // `vkrt help` names every command, in all_commands() order.
    size_t found = list.output.find("\n  " + c.name + " ", at);
    ASSERT_NE(found, std::string::npos) << list.output;
    at = found;
    RunResult help = run_vkrt(c.name + " --help");
    ASSERT_EQ(help.exit_code, 0) << help.output;
    EXPECT_EQ(help.output, cli::help_text(c));
    EXPECT_EQ(run_vkrt(c.name + " -h").output, help.output);
    EXPECT_EQ(run_vkrt("help " + c.name).output, help.output);
    // --help lists the everyday options (and --help-all when there are
    // advanced ones); --help-all lists every option.
    RunResult all = run_vkrt(c.name + " --help-all");
    ASSERT_EQ(all.exit_code, 0) << all.output;
    EXPECT_EQ(all.output, cli::help_text(c, true));
    std::set<std::string> everyday = {"-h"};
    for (const cli::Option& o : c.options)
      if (!o.advanced) everyday.insert(o.name);
    if (everyday.size() < c.options.size() + 1) everyday.insert("--help-all");
    EXPECT_EQ(listed_options(help.output), everyday);
    std::set<std::string> listed = listed_options(all.output);
    std::set<std::string> declared = {"-h"};
    // The text with its line wraps undone, to find the defaults in.
    const std::string flat = std::regex_replace(all.output, std::regex(R"(\s+)"), " ");
    for (const cli::Option& o : c.options) {
      declared.insert(o.name);
      EXPECT_NE(all.output.find("  " + o.name + (o.value.empty() ? "" : " " + o.value)), std::string::npos)
          << o.name;
      if (!o.fallback.empty()) EXPECT_NE(flat.find("(default: " + o.fallback + ")"), std::string::npos) << o.name;
      // The parser takes it, in both forms, and gives the value back.
      if (o.value.empty()) {
        EXPECT_TRUE(parse(c, {o.name}).flag(o.name)) << o.name;
        EXPECT_THROW(parse(c, {o.name + "=1"}), Error) << o.name;
      } else {
        EXPECT_EQ(parse(c, {o.name, "v1"}).value(o.name), "v1") << o.name;
        if (o.name.rfind("--", 0) == 0) EXPECT_EQ(parse(c, {o.name + "=v=2"}).value(o.name), "v=2") << o.name;
        EXPECT_THROW(parse(c, {o.name}), Error) << o.name << " without its value";
      }
    }
    EXPECT_EQ(listed, declared);
    EXPECT_THROW(parse(c, {"--no-such-option"}), Error);
    // Reading an option the command does not declare is a programming error.
    EXPECT_THROW(parse(c, {}).value("--no-such-option"), std::logic_error);
  }
  RunResult unknown = run_vkrt("help no-such-command");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("unknown command 'no-such-command'"), std::string::npos) << unknown.output;
}

// render's --help puts the everyday options first and keeps the developer
// knobs for --help-all, under their heading.
TEST(CliHelp, AdvancedOptionsAreUnderTheirHeading) {
  const std::string help = cli::help_text(cli::render_command());
  const std::string all = cli::help_text(cli::render_command(), true);
  for (const char* knob : {"--tri-test", "--box-test", "--grid-lambda", "--paths", "--profile", "--builder"}) {
    EXPECT_EQ(help.find(std::string("  ") + knob), std::string::npos) << knob;
    const size_t heading = all.find("advanced options (for measuring and development):");
    ASSERT_NE(heading, std::string::npos);
    EXPECT_GT(all.find(std::string("  ") + knob), heading) << knob;
  }
  for (const char* everyday : {"--size", "--spp", "--integrator", "--env", "-o", "--exposure"})
    EXPECT_NE(help.find(std::string("  ") + everyday), std::string::npos) << everyday;
  EXPECT_NE(help.find("  --help-all"), std::string::npos);
  EXPECT_LT(std::count(help.begin(), help.end(), '\n'), std::count(all.begin(), all.end(), '\n') - 10);
}

// A misspelt option, value or command names the one that was meant.
TEST(CliHelp, UnknownNamesSuggestTheNearestKnownOne) {
  auto message = [](const cli::Command& c, std::vector<std::string> words) -> std::string {
    try {
      cli::Args a = parse(c, words);
      (void)a;
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message(cli::render_command(), {"--sizes", "64"}).find("unknown option --sizes (did you mean --size?"),
            std::string::npos);
  EXPECT_NE(message(cli::render_command(), {"--widht", "64"}).find("did you mean --width?"), std::string::npos);
  EXPECT_NE(message(cli::bench_command(), {"--builder", "lbvh"}).find("did you mean --builders?"), std::string::npos);
  EXPECT_NE(message(cli::render_command(), {"-help"}).find("did you mean --help?"), std::string::npos);
  // Far from every name: no guess, the pointer to --help.
  const std::string far = message(cli::render_command(), {"--zzzzzz"});
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_NE(far.find("vkrt render --help lists the options"), std::string::npos) << far;

  struct Case {
    std::string args, expected;
  } cases[] = {
      {"render --integrator pth", "unknown integrator 'pth' (did you mean path? known: direct, path)"},
      {"render --view base-color", "unknown view mode 'base-color' (did you mean base-colour?"},
      {"render --sampler sobel", "did you mean sobol?"},
      {"render --builder lvbh", "unknown builder 'lvbh' (did you mean lbvh?"},
      {"render --layout bhv4", "did you mean bvh4?"},
      {"render --structure octre", "unknown structure 'octre' (did you mean octree?"},
      {"render --tonemap reinhardt", "did you mean reinhard?"},
      {"rendr", "unknown command 'rendr' (did you mean render?"},
  };
  for (const Case& c : cases) {
    RunResult r = run_vkrt(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << ": " << r.output;
  }
  EXPECT_EQ(nearest_name("--siz", {"--size", "--spp", "--seed"}), "--size");
  EXPECT_EQ(nearest_name("qqq", {"--size", "--spp"}), "");
  EXPECT_EQ(nearest_name("-x", {"-o", "--size"}), "") << "one letter: no guess";
  EXPECT_EQ(nearest_name("bvh", {"bvh2", "bvh4", "bvh8"}), "bvh2");  // one edit: the first of the nearest
  EXPECT_EQ(edit_distance("ab", "ba"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

// --size WxH (or W: square) works for render as for view, bench and rays,
// beside --width/--height; both at once is an error.
TEST(CliHelp, SizeIsOneOptionEverywhere) {
  for (const cli::Command& c : {cli::render_command(), cli::view_command(), cli::bench_command(), cli::rays_command()}) {
    bool has = false;
    for (const cli::Option& o : c.options) has = has || o.name == "--size";
    EXPECT_TRUE(has) << c.name;
  }
  const std::string image = temp_path("size/render.png");
  RunResult r = run_vkrt("render --size 24x16 --spp 1 -o " + image);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Image out = read_png(image);
  EXPECT_EQ(out.width, 24u);
  EXPECT_EQ(out.height, 16u);
  r = run_vkrt("render --size 20 --spp 1 -o " + image);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  out = read_png(image);
  EXPECT_EQ(out.width, 20u);
  EXPECT_EQ(out.height, 20u);
  r = run_vkrt("render --size 24x16 --width 8 -o " + image);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--size and --width/--height both set the image size: use one"), std::string::npos)
      << r.output;
  r = run_vkrt("render --size 24x -o " + image);
  EXPECT_NE(r.output.find("option --size must be W or WxH (pixels), got '24x'"), std::string::npos) << r.output;
  r = run_vkrt("render --size 16385x2 -o " + image);
  EXPECT_NE(r.output.find("option --size: W and H must be in [1, 16384], got '16385x2'"), std::string::npos)
      << r.output;
}

// Inspection views write PNG files through the display pass's mapping
// (render/view_mode_image.hpp): the PNG is the float image of the same
// render mapped by it, code for code.
TEST(CliOutput, InspectionViewsWritePng) {
  for (const char* view : {"normals", "base-colour", "depth", "heat-nodes"}) {
    const std::string png = temp_path(std::string("views/") + view + ".png");
    const std::string pfm = temp_path(std::string("views/") + view + ".pfm");
    const std::string common = std::string(" --size 24x16 --spp 2 --view ") + view;
    RunResult r = run_vkrt("render" + common + " -o " + png);
    ASSERT_EQ(r.exit_code, 0) << view << ": " << r.output;
    ASSERT_EQ(run_vkrt("render" + common + " -o " + pfm).exit_code, 0) << view;
    const Image linear = read_image(pfm);
    const uint32_t mode = parse_view_mode(view);
    const std::vector<uint32_t> want =
        view_mode_rgba8(linear, mode, view_mode_range(linear, mode), RenderSettings{}.light.background);
    const Image got = read_png(png);
    ASSERT_EQ(got.pixels.size(), want.size());
    size_t differ = 0;
    for (size_t i = 0; i < want.size(); ++i) {
      const glm::uvec4 w(want[i] & 255u, want[i] >> 8 & 255u, want[i] >> 16 & 255u, 255u);
      for (int c = 0; c < 3; ++c) differ += uint32_t(linear_to_srgb8(got.pixels[i][c])) != w[c];  // decode, re-encode
    }
    EXPECT_EQ(differ, 0u) << view;
    // And against the mapping written out here: a colour view is its value
    // sRGB-encoded; a heat view's largest value is the scale's top colour.
    size_t off = 0;
    for (size_t i = 0; i < want.size(); ++i) {
      const glm::vec4 p = linear.pixels[i];
      glm::uvec3 code;
      if (display_mode(mode) == gpu::DISPLAY_COLOUR) {
        code = {linear_to_srgb8(p.x), linear_to_srgb8(p.y), linear_to_srgb8(p.z)};
      } else if (mode == gpu::VIEW_HEAT_NODES) {
        const glm::vec3 c = gpu::colour_scale(p.x / view_mode_range(linear, mode));
        code = glm::uvec3(glm::round(glm::clamp(c, 0.0f, 1.0f) * 255.0f));
      } else {
        continue;
      }
      for (int c = 0; c < 3; ++c) off += uint32_t(linear_to_srgb8(got.pixels[i][c])) != code[c];
    }
    EXPECT_EQ(off, 0u) << view;
    if (std::string(view) == "heat-nodes")
      EXPECT_NE(r.output.find("--view heat-nodes: the colour scale runs from 0 to "), std::string::npos) << r.output;
  }
}

// The first run on a machine names the kernels it compiles and says when
// they are ready; a second run on the same cache loads them and says
// neither (issue 22, item 1).
TEST(CliOutput, AColdCacheSaysWhatItCompiles) {
  const std::string cache = temp_path("cold-cache");
  std::filesystem::remove_all(cache);
  std::filesystem::create_directories(cache);
  const std::string env = "MESA_SHADER_CACHE_DIR=" + cache;
  const std::string args = "render --size 8 --spp 1 --integrator direct -o " + temp_path("cold-cache.png");
  RunResult cold = test::run_vkrt_with_env(env, args);
  ASSERT_EQ(cold.exit_code, 0) << cold.output;
  if (cold.output.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "not lavapipe: its compile happens elsewhere";
  EXPECT_NE(cold.output.find("vkrt: compiling "), std::string::npos) << cold.output;
  EXPECT_NE(cold.output.find("later runs load them from the shader cache"), std::string::npos) << cold.output;
  EXPECT_NE(cold.output.find("vkrt: kernels ready after "), std::string::npos) << cold.output;
  RunResult warm = test::run_vkrt_with_env(env, args);
  ASSERT_EQ(warm.exit_code, 0) << warm.output;
  EXPECT_EQ(warm.output.find("compiling"), std::string::npos) << warm.output;
  EXPECT_EQ(warm.output.find("kernels ready"), std::string::npos) << warm.output;
}

TEST(CliHelp, DoubleDashEndsTheOptions) {
  cli::Args a = parse(cli::compare_command(), {"--json", "x.json", "--", "--a.png", "b.png"});
  EXPECT_EQ(a.positional(), (std::vector<std::string>{"--a.png", "b.png"}));
  EXPECT_EQ(a.value("--json"), "x.json");
}

TEST(CliHelp, VersionNamesTheRevisionAndTheDevice) {
  RunResult r = run_vkrt("--version");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(^vkrt \d+\.\d+\.\d+ \(git [0-9a-z.-]+\)\n)"))) << r.output;
  EXPECT_NE(r.output.find("\ndevice: "), std::string::npos) << r.output;
}

TEST(CliOutput, EqualsFormGivesTheSameRender) {
  std::string a = temp_path("eq_a.exr"), b = temp_path("eq_b.exr");
  RunResult ra = run_vkrt("render --width=24 --height=16 --spp=2 --sampler=r2 -o " + a);
  RunResult rb = run_vkrt("render --width 24 --height 16 --spp 2 --sampler r2 -o " + b);
  ASSERT_EQ(ra.exit_code, 0) << ra.output;
  ASSERT_EQ(rb.exit_code, 0) << rb.output;
  EXPECT_EQ(read_image(a).pixels, read_image(b).pixels);
}

TEST(CliOutput, QuietPrintsNothingAndStillWrites) {
  std::string out = temp_path("quiet.png"), json = temp_path("quiet.json");
  RunResult r = run_vkrt("render --width 16 --height 16 --spp 1 --quiet -o " + out + " --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "");
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_TRUE(std::filesystem::exists(json));
  // Errors still show.
  RunResult bad = run_vkrt("render --quiet --spp 0");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("--spp must be"), std::string::npos) << bad.output;
}

// An output that cannot be written fails before the scene is loaded, with
// the system's reason; a missing folder is made by every command.
TEST(CliOutput, OutputsAreCheckedBeforeAnyWork) {
  RunResult r = run_vkrt("render -o /proc/no-such-dir/a.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("cannot write /proc/no-such-dir/a.png: "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("loaded"), std::string::npos) << "it loaded the scene first: " << r.output;
  RunResult json = run_vkrt("render --width 8 --height 8 -o " + temp_path("ok.png") + " --json /proc/x.json");
  EXPECT_EQ(json.exit_code, 1);
  EXPECT_NE(json.output.find("cannot write /proc/x.json: "), std::string::npos) << json.output;
  EXPECT_EQ(json.output.find("loaded"), std::string::npos) << json.output;

  std::string dir = temp_path("made/for/render");
  std::filesystem::remove_all(temp_path("made"));
  RunResult made = run_vkrt("render --width 8 --height 8 --spp 1 -o " + dir + "/a.png --json " + dir + "/a.json");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/a.png"));
  RunResult compared = run_vkrt("compare " + dir + "/a.png " + dir + "/a.png --json " + temp_path("made/c/d/x.json"));
  ASSERT_EQ(compared.exit_code, 0) << compared.output;
  EXPECT_TRUE(std::filesystem::exists(temp_path("made/c/d/x.json")));
  // A file where a folder should be.
  RunResult over = run_vkrt("compare " + dir + "/a.png " + dir + "/a.png --json " + dir + "/a.png/x.json");
  EXPECT_EQ(over.exit_code, 1);
  EXPECT_NE(over.output.find("cannot write " + dir + "/a.png/x.json: cannot make its folder"), std::string::npos)
      << over.output;
}

TEST(CliOutput, ImageExtensionsIgnoreCase) {
  std::string upper = temp_path("CASE.PNG"), lower = temp_path("case.png"), exr = temp_path("case.EXR");
  ASSERT_EQ(run_vkrt("render --width 16 --height 8 --spp 1 -o " + upper).exit_code, 0);
  ASSERT_EQ(run_vkrt("render --width 16 --height 8 --spp 1 -o " + lower).exit_code, 0);
  ASSERT_EQ(run_vkrt("render --width 16 --height 8 --spp 1 -o " + exr).exit_code, 0);
  EXPECT_EQ(read_image(upper).pixels, read_image(lower).pixels);
  RunResult c = run_vkrt("compare " + upper + " " + lower);
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_NE(c.output.find("rmse 0 "), std::string::npos) << c.output;
  EXPECT_EQ(read_image(exr).width, 16u);
}

// build-stats: a header row, rows within 120 columns, "-" for the GPU time
// of CPU builders (not 0.00).
TEST(CliOutput, BuildStatsIsATableWithinTheWidth) {
  RunResult r = run_vkrt("build-stats procedural:terrain:3000 --reps 1 --builder lbvh,sah-sweep,median-object");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\nscene                builder        triangles    gpu ms   host ms  spread"), std::string::npos)
      << r.output;
  std::istringstream lines(r.output);
  int rows = 0;
  for (std::string l; std::getline(lines, l);) {
    if (l.rfind("vkrt: ", 0) == 0 || l.rfind("device: ", 0) == 0) continue;
    EXPECT_LE(l.size(), 120u) << l;
    std::istringstream words(l);
    std::string scene, builder, triangles, gpu;
    words >> scene >> builder >> triangles >> gpu;
    if (builder == "sah-sweep" || builder == "median-object") {
      EXPECT_EQ(gpu, "-") << l;
      ++rows;
    }
    if (builder == "lbvh") EXPECT_GT(std::stod(gpu), 0.0) << l;
  }
  EXPECT_EQ(rows, 2);
}

// vkrt bench: a header, rows within 120 columns, a line per long step, and
// the lavapipe ray query left out where it would be slow (said in the
// record), unless --slow-references.
TEST(CliOutput, BenchIsATableAndSkipsSlowReferences) {
  std::string json = temp_path("bench_table.json");
  RunResult r = run_vkrt("bench procedural:terrain:300000 --builders lbvh,driver-as --reps 1 --size 256 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\n  builder/layout     build ms   +-    MiB  SAH x  primary   shadow  diffuse   +-  wrong\n"),
            std::string::npos)
      << r.output;
  // One line per builder and layout, then the verdict.
  EXPECT_NE(r.output.find("\n  lbvh/bvh4 "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\nfastest build: lbvh"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\nfastest trace: lbvh"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("vkrt: [1/1] lbvh: 1 timed builds after a warm-up, then 6 ray sets in 3 layouts"),
            std::string::npos)
      << r.output;
  std::istringstream lines(r.output);
  for (std::string l; std::getline(lines, l);)
    if (l.rfind("vkrt: ", 0) != 0 && l.rfind("device: ", 0) != 0) EXPECT_LE(l.size(), 100u) << l;
  std::ifstream in(json);
  nlohmann::json records = nlohmann::json::parse(in);
  bool driver = false;
  for (const auto& rec : records) {
    if (rec["builder"] != "driver-as") continue;
    driver = true;
    if (rec.contains("skipped")) GTEST_SKIP() << "no ray query on this device: " << rec["skipped"];
    if (r.output.find("llvmpipe") != std::string::npos) {  // a CPU device
      ASSERT_TRUE(rec.contains("trace_skipped")) << rec.dump();
      EXPECT_NE(rec["trace_skipped"].get<std::string>().find("--slow-references traces it"), std::string::npos);
      EXPECT_TRUE(rec["mrays"].empty()) << rec.dump();
      // Each empty column says why; the CPU behind a CPU driver is named.
      EXPECT_NE(r.output.find("note: driver-as: no trace columns: ray query on a CPU device"), std::string::npos)
          << r.output;
      EXPECT_NE(r.output.find("note: driver-as-fast-build: no trace columns: built for its build time only"),
                std::string::npos)
          << r.output;
      EXPECT_FALSE(rec["host_cpu"].get<std::string>().empty());
      EXPECT_NE(r.output.find(" on " + rec["host_cpu"].get<std::string>()), std::string::npos) << r.output;
    }
  }
  EXPECT_TRUE(driver);
}

// ---- camera ------------------------------------------------------------------

// Corners of `b` in the image of `c` (aspect w/h): the largest of |x| / tan_x
// and |y| / tan_y, i.e. 1 on the image's edge; infinity behind the camera.
double largest_extent(const Camera& c, const Bounds& b, double aspect) {
  glm::dvec3 f(c.forward), u(c.up), r = glm::normalize(glm::cross(f, u));
  double ty = std::tan(0.5 * double(c.yfov)), tx = aspect * ty, worst = 0;
  for (int i = 0; i < 8; ++i) {
    glm::dvec3 p((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
    glm::dvec3 v = p - glm::dvec3(c.position);
    double z = glm::dot(v, f);
    if (!(z > 0)) return INFINITY;
    worst = std::max({worst, std::abs(glm::dot(v, r)) / (z * tx), std::abs(glm::dot(v, u)) / (z * ty)});
  }
  return worst;
}

// Automatic framing fits the box's corners to both fields of view with the
// stated margin, and no further away: some corner touches the margin.
TEST(Framing, BoxFitsBothFieldsOfViewWithTheMargin) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> pos(-50.0f, 50.0f), size(0.01f, 30.0f);
  for (float aspect : {0.25f, 0.5f, 0.75f, 1.0f, 4.0f / 3.0f, 16.0f / 9.0f, 4.0f}) {
    for (int k = 0; k < 50; ++k) {
      Bounds b;
      glm::vec3 lo(pos(rng), pos(rng), pos(rng));
      b.grow(lo);
      b.grow(lo + glm::vec3(size(rng), size(rng) * (k % 5 == 0 ? 0.0f : 1.0f), size(rng)));  // flat ones too
      for (float yfov : {0.3f, DEFAULT_YFOV, 1.5f}) {
        Camera c = frame_camera(b, yfov, aspect);
        double e = largest_extent(c, b, aspect) * FRAME_MARGIN;
        EXPECT_LE(e, 1.0 + 1e-4) << "aspect " << aspect << " box " << k << " fov " << yfov;
        EXPECT_GE(e, 1.0 - 1e-3) << "aspect " << aspect << " box " << k << " fov " << yfov << ": farther than needed";
      }
    }
  }
}

// The largest projected offset of `points` from the image centre, in units
// of the half-width / half-height (1: on the border; infinity: behind).
double largest_point_extent(const Camera& c, const std::vector<glm::vec3>& points, double aspect) {
  glm::dvec3 f(c.forward), u(c.up), r = glm::normalize(glm::cross(f, u));
  double ty = std::tan(0.5 * double(c.yfov)), tx = aspect * ty, worst = 0;
  for (const glm::vec3& p : points) {
    glm::dvec3 v = glm::dvec3(p) - glm::dvec3(c.position);
    double z = glm::dot(v, f);
    if (!(z > 0)) return INFINITY;
    worst = std::max({worst, std::abs(glm::dot(v, r)) / (z * tx), std::abs(glm::dot(v, u)) / (z * ty)});
  }
  return worst;
}

Bounds box_of(glm::vec3 lo, glm::vec3 hi) {
  Bounds b;
  b.grow(lo);
  b.grow(hi);
  return b;
}

// Issue 22: the automatic view follows the model's shape. The front is the
// horizontal axis of least extent, seen at three-quarters from above;
// flat models are seen from higher up.
TEST(Framing, AutoViewFollowsTheModelsShape) {
  const float degree = 3.14159265f / 180.0f;
  const glm::vec3 thin_x = auto_view_direction(box_of({-0.1f, -1, -1}, {0.1f, 1, 1}));
  EXPECT_GT(thin_x.x, std::abs(thin_x.z)) << "a model thin along x is seen from +x";
  const glm::vec3 thin_z = auto_view_direction(box_of({-1, -1, -0.1f}, {1, 1, 0.1f}));
  EXPECT_GT(thin_z.z, std::abs(thin_z.x)) << "a model thin along z is seen from +z";
  const glm::vec3 cube = auto_view_direction(box_of({-1, -1, -1}, {1, 1, 1}));
  EXPECT_GT(cube.z, cube.x) << "a tie keeps glTF's front, +z";
  const glm::vec3 nearly = auto_view_direction(box_of({-0.9f, -1, -1}, {0.9f, 1, 1}));
  EXPECT_GT(nearly.z, nearly.x) << "as deep as wide, nearly: still +z";
  for (glm::vec3 d : {thin_x, thin_z, cube}) {
    EXPECT_NEAR(glm::length(d), 1.0f, 1e-6f);
    EXPECT_NEAR(std::asin(d.y), 20.0f * degree, 1e-4f) << "looks down 20 degrees";
    const float off_front = std::atan2(std::min(std::abs(d.x), std::abs(d.z)), std::max(std::abs(d.x), std::abs(d.z)));
    EXPECT_NEAR(off_front, 35.0f * degree, 1e-4f) << "a three-quarter view";
  }
  const glm::vec3 flat = auto_view_direction(box_of({-10, 0, -8}, {10, 1, 8}));
  EXPECT_NEAR(std::asin(flat.y), 55.0f * degree, 1e-4f) << "a flat model is seen from higher up";
  const glm::vec3 tall = auto_view_direction(box_of({-1, 0, -1}, {1, 30, 1}));
  EXPECT_NEAR(std::asin(tall.y), 20.0f * degree, 1e-4f);
}

// It fits the model's own outline: every vertex inside both fields of view
// with the margin, one of them on it, and no farther than the box's fit
// (for a sphere, nearer: the box's corners stick out of its outline).
TEST(Framing, AutoCameraFitsTheVerticesWithTheMargin) {
  std::mt19937 rng(9);
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::uniform_real_distribution<float> pos(-40.0f, 40.0f), radius(0.05f, 20.0f);
  for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f, 3.0f}) {
    for (int k = 0; k < 20; ++k) {
      const glm::vec3 centre(pos(rng), pos(rng), pos(rng));
      const glm::vec3 stretch(radius(rng), radius(rng) * (k % 4 == 0 ? 0.1f : 1.0f), radius(rng));
      std::vector<glm::vec3> points;
      Bounds b;
      for (int i = 0; i < 400; ++i) {
        glm::vec3 d = glm::normalize(glm::vec3(n(rng), n(rng), n(rng)));
        points.push_back(centre + d * stretch);
        b.grow(points.back());
      }
      for (float yfov : {0.4f, DEFAULT_YFOV, 1.4f}) {
        const Camera c = auto_camera(b, points, yfov, aspect);
        const double e = largest_point_extent(c, points, aspect) * FRAME_MARGIN;
        EXPECT_LE(e, 1.0 + 1e-4) << "aspect " << aspect << " model " << k;
        EXPECT_GE(e, 1.0 - 1e-3) << "aspect " << aspect << " model " << k << ": farther than needed";
        const Camera boxed = auto_camera(b, {}, yfov, aspect);
        EXPECT_LE(glm::length(c.position - b.centre()), glm::length(boxed.position - b.centre()) * (1 + 1e-5f));
        EXPECT_GT(glm::dot(c.forward, boxed.forward), 1.0f - 1e-5f) << "the same direction, from nearer";
      }
    }
  }
}

// Far from the origin (where centre + a unit step rounds to the centre) and
// for a single point, framing still gives a camera, and the box fits.
TEST(Framing, FarFromTheOriginAndAPoint) {
  for (float at : {1e6f, 1e8f, 3e12f}) {
    Bounds b;
    b.grow(glm::vec3(at));
    b.grow(glm::vec3(at) + glm::vec3(at * 1e-3f));
    Camera c = frame_camera(b, DEFAULT_YFOV, 1.5f);
    EXPECT_LE(largest_extent(c, b, 1.5) * FRAME_MARGIN, 1.0 + 1e-3) << at;
  }
  Bounds point;
  point.grow(glm::vec3(1e8f));
  EXPECT_NO_THROW(frame_camera(point));
}

// A failed command removes the folders it made for its outputs.
TEST(CliOutput, AFailedRenderLeavesNoFolders) {
  std::filesystem::remove_all(temp_path("never"));
  RunResult r = run_vkrt("render " + temp_path("no-such-scene.glb") + " -o " + temp_path("never/a/b.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(temp_path("never"))) << r.output;
  RunResult cam = run_vkrt("render --eye 1,2 -o " + temp_path("never/c.png"));
  EXPECT_NE(cam.output.find("--eye must be X,Y,Z"), std::string::npos) << cam.output;
  EXPECT_FALSE(std::filesystem::exists(temp_path("never"))) << "checked before the folder is made";
}

// The same through the renderer: portrait, square and landscape renders of
// a scene keep every border pixel's centre off the scene (primitive AOV),
// and the scene reaches near two opposite borders.
TEST(Framing, RendersKeepTheSceneInsideTheImage) {
  for (auto size : {std::pair{24u, 60u}, std::pair{40u, 40u}, std::pair{80u, 30u}}) {
    const uint32_t w = size.first, h = size.second;  // not a structured binding: clang 14 cannot capture those
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    std::string out = temp_path("frame.exr");
    RunResult r = run_vkrt("render procedural:terrain:2000 --spp 1 --aov primid -o " + out + " --width " +
                           std::to_string(w) + " --height " + std::to_string(h));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    Image prim = read_image(temp_path("frame.primid.exr"));
    auto hit = [&](uint32_t x, uint32_t y) { return prim.pixels[y * w + x].x >= 0.0f; };
    uint32_t x_lo = w, x_hi = 0, y_lo = h, y_hi = 0;
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x)
        if (hit(x, y)) {
          x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x), y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
          EXPECT_TRUE(x > 0 && y > 0 && x + 1 < w && y + 1 < h) << "border pixel " << x << "," << y << " sees the scene";
        }
    ASSERT_LE(x_lo, x_hi);
    // Tight in at least one direction: within 3 pixels of both borders.
    bool wide = x_lo <= 3 && x_hi + 4 >= w, tall = y_lo <= 3 && y_hi + 4 >= h;
    EXPECT_TRUE(wide || tall) << "x " << x_lo << "-" << x_hi << ", y " << y_lo << "-" << y_hi;
  }
}

nlohmann::json render_json(const std::string& args, const std::string& json_name) {
  std::string json = temp_path(json_name);
  RunResult r = run_vkrt("render " + args + " --json " + json);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json);
  return nlohmann::json::parse(in);
}

std::string vec(const nlohmann::json& v) {
  char b[128];
  std::snprintf(b, sizeof b, "%.9g,%.9g,%.9g", v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  return b;
}

// The camera line and JSON let a render be repeated: --eye, --look-at, --up
// and --fov with the automatic camera's values give the same image bit for
// bit; other values give another image.
TEST(CameraFlags, PrintedAutomaticCameraRepeatsTheRender) {
  const std::string scene = "procedural:terrain:2000", size = " --width 40 --height 24 --spp 2";
  std::string auto_out = temp_path("cam_auto.exr"), again = temp_path("cam_again.exr");
  RunResult r = run_vkrt("render " + scene + size + " -o " + auto_out + " --json " + temp_path("cam_auto.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(vkrt: camera \(automatic framing\): (eye [^\n]*)\n)")))
      << r.output;
  std::string flags = std::regex_replace(m[1].str(), std::regex("(eye|look-at|up|fov) "), "--$1 ");
  RunResult r2 = run_vkrt("render " + scene + size + " -o " + again + " " + flags);
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_EQ(read_image(auto_out).pixels, read_image(again).pixels) << flags;

  std::ifstream in(temp_path("cam_auto.json"));
  nlohmann::json j = nlohmann::json::parse(in)["camera"];
  EXPECT_EQ(j["source"], "automatic framing");
  // Moved, the image changes; --fov alone keeps the framing's direction.
  std::string moved = temp_path("cam_moved.exr");
  ASSERT_EQ(run_vkrt("render " + scene + size + " -o " + moved + " --eye 0,0,300 --look-at " + vec(j["look_at"]))
                .exit_code,
            0);
  EXPECT_NE(read_image(auto_out).pixels, read_image(moved).pixels);
  nlohmann::json narrow = render_json(scene + size + " -o " + temp_path("cam_fov.exr") + " --fov 20", "cam_fov.json");
  EXPECT_NEAR(narrow["camera"]["fov_degrees"].get<double>(), 20.0, 1e-5);
  EXPECT_EQ(vec(narrow["camera"]["look_at"]), vec(j["look_at"]));

  RunResult bad = run_vkrt("render " + scene + " --eye 1,2,3 --look-at 1,2,3");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("eye and look-at point must differ"), std::string::npos) << bad.output;
  RunResult parallel = run_vkrt("render " + scene + " --eye 0,10,0 --look-at 0,0,0 --up 0,1,0");
  EXPECT_NE(parallel.output.find("up must not be parallel"), std::string::npos) << parallel.output;
  RunResult nan = run_vkrt("render " + scene + " --eye 1,nan,3");
  EXPECT_NE(nan.output.find("--eye must be X,Y,Z"), std::string::npos) << nan.output;
  RunResult fov = run_vkrt("render " + scene + " --fov 180");
  EXPECT_NE(fov.output.find("--fov must be a number of degrees in (0, 180)"), std::string::npos) << fov.output;
}

// A file's cameras by index and by name; auto ignores them; a wrong one is
// an error listing them.
TEST(CameraFlags, FileCamerasByIndexAndName) {
  nlohmann::json gltf = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0, 1, 2}}}}},
      {"nodes",
       {{{"mesh", 0}},
        {{"camera", 0}, {"translation", {0.0, 0.0, 3.0}}},
        {{"camera", 1}, {"translation", {0.5, 0.0, 4.0}}, {"name", "side node"}}}},
      {"cameras",
       {{{"type", "perspective"}, {"name", "front"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.01}}}},
        {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.01}}}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
      {"buffers", {{{"byteLength", 36}, {"uri", "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0}}}}}};
  std::string path = temp_path("two_cameras.gltf");
  std::ofstream(path) << gltf.dump();
  const std::string base = path + " --width 16 --height 16 --spp 1 -o " + temp_path("cams.exr");
  auto source = [&](const std::string& flags) {
    return render_json(base + flags, "cams.json")["camera"]["source"].get<std::string>();
  };
  EXPECT_EQ(source(""), "file camera 0 'front'");
  EXPECT_EQ(source(" --camera 1"), "file camera 1 'side node'");
  EXPECT_EQ(source(" --camera 'side node'"), "file camera 1 'side node'");
  EXPECT_EQ(source(" --camera front"), "file camera 0 'front'");
  EXPECT_EQ(source(" --camera auto"), "automatic framing");
  nlohmann::json side = render_json(base + " --camera 1", "cams.json")["camera"];
  EXPECT_EQ(vec(side["eye"]), "0.5,0,4");
  EXPECT_NEAR(side["fov_degrees"].get<double>(), 0.5 * 180 / M_PI, 1e-5);
  RunResult bad = run_vkrt("render " + base + " --camera back");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("--camera back: no such camera (the file's cameras: 0 'front' 1 'side node'; or auto)"),
            std::string::npos)
      << bad.output;
  EXPECT_NE(run_vkrt("render " + base + " --camera 2").output.find("no such camera"), std::string::npos);
}

// --turntable N: numbered files; frame 0 is the plain render; the camera
// turns about the vertical through its look-at point at a fixed distance.
TEST(CameraFlags, TurntableWritesNumberedFrames) {
  const std::string scene = "procedural:terrain:2000", size = " --width 20 --height 16 --spp 1";
  std::string stem = temp_path("turn/t");
  std::filesystem::remove_all(temp_path("turn"));
  std::string json = temp_path("turn.json");
  RunResult r = run_vkrt("render " + scene + size + " --turntable 3 -o " + stem + ".exr --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json);
  nlohmann::json frames = nlohmann::json::parse(in);
  ASSERT_EQ(frames.size(), 3u);
  std::string plain = temp_path("turn_plain.exr");
  ASSERT_EQ(run_vkrt("render " + scene + size + " -o " + plain).exit_code, 0);
  EXPECT_EQ(read_image(stem + "-0000.exr").pixels, read_image(plain).pixels);
  auto dvec = [](const nlohmann::json& v) { return glm::dvec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>()); };
  glm::dvec3 look = dvec(frames[0]["camera"]["look_at"]);
  glm::dvec3 e0 = dvec(frames[0]["camera"]["eye"]) - look;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(frames[i]["output"], stem + "-000" + std::to_string(i) + ".exr");
    EXPECT_TRUE(std::filesystem::exists(stem + "-000" + std::to_string(i) + ".exr"));
    glm::dvec3 e = dvec(frames[i]["camera"]["eye"]) - look;
    EXPECT_NEAR(e.y, e0.y, 1e-4 * glm::length(e0));
    EXPECT_NEAR(glm::length(e), glm::length(e0), 1e-4 * glm::length(e0));
    double angle = std::atan2(e.x, e.z) - std::atan2(e0.x, e0.z);
    EXPECT_NEAR(std::remainder(angle - 2 * M_PI * i / 3, 2 * M_PI), 0.0, 1e-4) << "frame " << i;
  }
  EXPECT_NE(read_image(stem + "-0001.exr").pixels, read_image(stem + "-0000.exr").pixels);
}

// vkrt rays writes the bench's rays bit for bit, and they trace to the
// reference's hits through vkrt trace.
TEST(RaysCommand, FilesHoldTheBenchRaysAndTraceToTheReference) {
  const std::string scene = "procedural:terrain:3000", prefix = temp_path("rays/terrain");
  RunResult r = run_vkrt("rays " + scene + " -o " + prefix + " --size 32x24 --count 500");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Scene s = load_scene(scene);
  const BenchRays bench = make_bench_rays(s, 32, 24);
  auto same = [](const std::vector<Ray>& a, const std::vector<Ray>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Ray)) == 0;
  };
  EXPECT_TRUE(same(read_rays(prefix + ".primary.rays"), bench.primary));
  EXPECT_TRUE(same(read_rays(prefix + ".shadow.rays"), bench.shadow));
  EXPECT_TRUE(same(read_rays(prefix + ".diffuse.rays"), bench.diffuse));
  EXPECT_TRUE(same(read_rays(prefix + ".closeup.rays"), bench.closeup));
  EXPECT_TRUE(same(read_rays(prefix + ".ao.rays"), bench.ao));
  EXPECT_TRUE(same(read_rays(prefix + ".random.rays"), random_rays(s.bounds(), 500, 1)));  // --count given
  // Without --count the random set is the bench's.
  RunResult bench_random = run_vkrt("rays " + scene + " -o " + prefix + "-bench --size 32x24 --sets random");
  ASSERT_EQ(bench_random.exit_code, 0) << bench_random.output;
  EXPECT_TRUE(same(read_rays(prefix + "-bench.random.rays"), bench.random));
  EXPECT_EQ(bench.random.size(), bench.primary.size() / 4);
  // The close-up camera sees the object's centre: more of its rays hit.
  size_t primary_hits = 0, closeup_hits = 0;
  for (const RefHit& h : bench.primary_ref) primary_hits += h.prim != gpu::HIT_NONE;
  for (const RefHit& h : bench.closeup_ref) closeup_hits += h.prim != gpu::HIT_NONE;
  EXPECT_GT(closeup_hits, primary_hits);
  // AO rays end at 0.2 x the diagonal.
  for (const Ray& ray : bench.ao) ASSERT_EQ(ray.dir_tmax.w, 0.2f * glm::length(s.bounds().extent()));
  EXPECT_TRUE(same(read_rays(prefix + ".edges.rays"), edge_rays(s, 32, 24, 500, 1)));
  // Each edge ray aims at a triangle corner or an edge midpoint (origin +
  // direction, within the float rounding of the scene's coordinates).
  {
    const double tolerance = 1e-6 * glm::length(s.bounds().extent());
    for (const Ray& ray : read_rays(prefix + ".edges.rays")) {
      const glm::dvec3 target = glm::dvec3(glm::vec3(ray.origin_tmin)) + glm::dvec3(glm::vec3(ray.dir_tmax));
      double nearest = INFINITY;
      for (size_t t = 0; t < s.positions.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
          glm::dvec3 a(s.positions[t + k]), b(s.positions[t + (k + 1) % 3]);
          nearest = std::min({nearest, glm::distance(target, a), glm::distance(target, 0.5 * (a + b))});
        }
      ASSERT_LE(nearest, tolerance) << "an edge ray that aims at no corner or edge midpoint";
    }
  }
  EXPECT_EQ(read_rays(prefix + ".nonfinite.rays").size(), 500u);
  // The hard cases through vkrt trace: the edge rays agree with the
  // double-precision reference (no leak through a shared edge: a miss
  // where the reference hits clear of every edge would count; rays through
  // the terrain's outer border may miss, as the reference says), and every
  // non-finite ray misses.
  for (const char* set : {"edges", "nonfinite"}) {
    std::string hits = prefix + "." + set + ".hits";
    RunResult t = run_vkrt("trace " + scene + " --rays " + prefix + "." + set + ".rays --hits " + hits);
    ASSERT_EQ(t.exit_code, 0) << t.output;
    const std::vector<Hit> got = read_hits(hits);
    if (std::string(set) == "nonfinite") {
      for (const Hit& h : got) EXPECT_EQ(h.prim, gpu::HIT_NONE);
      continue;
    }
    const std::vector<Ray> rays = edge_rays(s, 32, 24, 500, 1);
    const std::vector<RefHit> ref = ReferenceBvh(s.positions).trace_all(rays);
    HitComparison cmp;
    size_t hit = 0;
    const Bounds b = s.bounds();
    for (size_t i = 0; i < got.size(); ++i) {
      compare_hit(s.positions, rays[i], got[i], ref[i], cmp);
      hit += got[i].prim != gpu::HIT_NONE;
      // A hit where the reference misses is only allowed on the terrain's
      // outer border (a ray exactly through a border edge or corner).
      if (got[i].prim != gpu::HIT_NONE && ref[i].prim == gpu::HIT_NONE) {
        glm::vec3 p = glm::vec3(rays[i].origin_tmin) + got[i].t * glm::vec3(rays[i].dir_tmax);
        float e = 1e-4f * glm::length(b.extent());
        EXPECT_TRUE(std::abs(p.x - b.lo.x) < e || std::abs(p.x - b.hi.x) < e || std::abs(p.y - b.lo.y) < e ||
                    std::abs(p.y - b.hi.y) < e)
            << "ray " << i << " hits at " << p.x << "," << p.y << "," << p.z << " where the reference misses";
      }
    }
    EXPECT_EQ(cmp.false_miss, 0u) << cmp.summary();
    EXPECT_EQ(cmp.wrong_prim, 0u) << cmp.summary();
    EXPECT_GT(hit, 450u) << "most edge rays pass through the inside of the terrain";
  }
  EXPECT_EQ(bench.primary.size(), 32u * 24u);
  EXPECT_NE(r.output.find(prefix + ".shadow.rays: " + std::to_string(bench.shadow.size()) + " rays (vkrt trace " +
                          scene + " --rays " + prefix + ".shadow.rays --hits HITS --any-hit)"),
            std::string::npos)
      << r.output;
  for (const char* set : {"primary", "diffuse"}) {
    std::string hits = prefix + "." + set + ".hits";
    RunResult t = run_vkrt("trace " + scene + " --rays " + prefix + "." + set + ".rays --hits " + hits);
    ASSERT_EQ(t.exit_code, 0) << t.output;
    const std::vector<Hit> got = read_hits(hits);
    const std::vector<RefHit>& ref = std::string(set) == "primary" ? bench.primary_ref : bench.diffuse_ref;
    const std::vector<Ray>& rays = std::string(set) == "primary" ? bench.primary : bench.diffuse;
    ASSERT_EQ(got.size(), ref.size());
    HitComparison cmp;
    for (size_t i = 0; i < got.size(); ++i) compare_hit(s.positions, rays[i], got[i], ref[i], cmp);
    EXPECT_TRUE(cmp.exact()) << set << ": " << cmp.summary();
  }
  RunResult bad = run_vkrt("rays " + scene + " -o " + prefix + " --sets primary,sideways");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("unknown ray set 'sideways'"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace vkrt
