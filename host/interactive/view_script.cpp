#include "interactive/view_script.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "check.hpp"

namespace vkrt {

namespace {

// Arguments each action takes.
const std::map<std::string, size_t>& action_arity() {
  static const std::map<std::string, size_t> arity = {
      {"resize", 2},  {"minimise", 0}, {"restore", 0},       {"builder", 1}, {"sampler", 1},
      {"filter", 1},  {"view", 1},     {"spp-per-frame", 1}, {"shadows", 1}, {"ao", 1},
      {"ao-distance", 1}, {"exposure", 1}, {"load", 1},      {"screenshot", 1}, {"window-screenshot", 1}, {"key", 1},
      {"orbit", 2},   {"zoom", 1},     {"pan", 2}};
  return arity;
}

bool is_number(const std::string& s) {
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0';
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
    for (const char* numeric : {"resize", "orbit", "zoom", "pan", "ao", "ao-distance", "exposure"})
      if (a.name == numeric)
        for (const std::string& arg : a.args)
          if (!is_number(arg)) throw fail(a.name + ": '" + arg + "' is not a number");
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
