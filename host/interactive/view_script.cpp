#include "interactive/view_script.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "check.hpp"
#include "gpu/build_bvh.hpp"
#include "render/render_settings.hpp"

namespace vkrt {

namespace {

// Arguments each action takes.
const std::map<std::string, size_t>& action_arity() {
  static const std::map<std::string, size_t> arity = {
      {"resize", 2},      {"minimise", 0},    {"restore", 0}, {"builder", 1},     {"sampler", 1},
      {"filter", 1},      {"view", 1},        {"spp-per-frame", 1}, {"shadows", 1}, {"ao", 1},
      {"ao-distance", 1}, {"exposure", 1},    {"load", 1},    {"screenshot", 1},  {"window-screenshot", 1},
      {"key", 1},         {"orbit", 2},       {"zoom", 1},    {"pan", 2},         {"integrator", 1},
      {"bounces", 1},     {"play", 0},        {"pause", 0},   {"time", 1}};
  return arity;
}

// A finite number in [lo, hi] (an integer when `integer`), or why not.
std::string number_problem(const std::string& s, double lo, double hi, bool integer) {
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) return "'" + s + "' is not a number";
  if (integer && v != std::floor(v)) return "'" + s + "' is not an integer";
  if (v < lo || v > hi) {
    char range[80];
    std::snprintf(range, sizeof range, " is outside [%g, %g]", lo, hi);
    return "'" + s + "'" + range;
  }
  return "";
}

// Why the arguments of `a` are wrong, or "" when they are fine.
std::string argument_problem(const ViewAction& a) {
  const std::vector<std::string>& v = a.args;
  auto number = [&](size_t i, double lo, double hi, bool integer) { return number_problem(v[i], lo, hi, integer); };
  auto named = [&](auto parse) -> std::string {
    try {
      parse(v[0]);
      return "";
    } catch (const Error& e) {
      return e.what();
    }
  };
  if (a.name == "resize") {
    std::string p = number(0, 1, 16384, true);
    return p.empty() ? number(1, 1, 16384, true) : p;
  }
  if (a.name == "builder") return named(parse_builder);
  if (a.name == "sampler") return named(parse_sampler);
  if (a.name == "filter") return named(parse_filter);
  if (a.name == "view") return named(parse_view_mode);
  if (a.name == "integrator") return named(parse_integrator);
  if (a.name == "bounces") return number(0, 0, 1024, true);
  if (a.name == "spp-per-frame") return v[0] == "auto" ? "" : number(0, 1, 1024, true);
  if (a.name == "shadows") return v[0] == "on" || v[0] == "off" ? "" : "'" + v[0] + "' is not on or off";
  if (a.name == "ao") return number(0, 0, 1024, true);
  if (a.name == "ao-distance") return number(0, 0, 1e30, false);
  if (a.name == "exposure") return number(0, -64, 64, false);
  if (a.name == "orbit" || a.name == "pan") {
    std::string p = number(0, -1e6, 1e6, false);
    return p.empty() ? number(1, -1e6, 1e6, false) : p;
  }
  if (a.name == "zoom") return number(0, -1e6, 1e6, false);
  if (a.name == "time") return number(0, -1e9, 1e9, false);
  if (a.name == "key") {
    for (const char* k : {"f", "r", "h", "p", "space", "escape"})
      if (v[0] == k) return "";
    return "unknown key '" + v[0] + "' (f, r, h, p, space, escape)";
  }
  return "";
}

}  // namespace

std::vector<ViewAction> parse_view_script(const std::string& text, const std::string& source) {
  std::vector<ViewAction> actions;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string frame;
    if (!(words >> frame)) continue;
    auto fail = [&](const std::string& why) -> Error {
      return Error(source + ":" + std::to_string(number) + ": " + why);
    };
    ViewAction a;
    a.line = number;
    char* end = nullptr;
    unsigned long f = std::strtoul(frame.c_str(), &end, 10);
    if (*end != '\0' || frame[0] == '-' || f > UINT32_MAX) throw fail("'" + frame + "' is not a frame number");
    a.frame = uint32_t(f);
    if (!(words >> a.name)) throw fail("an action must follow the frame number");
    auto it = action_arity().find(a.name);
    if (it == action_arity().end()) throw fail("unknown action '" + a.name + "'");
    for (std::string w; words >> w;) a.args.push_back(w);
    if (a.args.size() != it->second)
      throw fail(a.name + " takes " + std::to_string(it->second) + " argument(s), not " +
                 std::to_string(a.args.size()));
    if (std::string why = argument_problem(a); !why.empty()) throw fail(a.name + ": " + why);
    actions.push_back(std::move(a));
  }
  std::stable_sort(actions.begin(), actions.end(),
                   [](const ViewAction& x, const ViewAction& y) { return x.frame < y.frame; });
  return actions;
}

std::vector<ViewAction> load_view_script(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw Error(path + ": cannot read the view script");
  std::stringstream text;
  text << f.rdbuf();
  return parse_view_script(text.str(), path);
}

}  // namespace vkrt
