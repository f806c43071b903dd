#include "cli/args.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "check.hpp"
#include "util/nearest_name.hpp"

namespace vkrt::cli {

Args::Args(int argc, char** argv, int first, const Command& command)
    : command_(command.name), options_(command.options) {
  bool options_ended = false;
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (options_ended || a.size() < 2 || a[0] != '-') {
      positional_.push_back(a);
      continue;
    }
    if (a == "--") {
      options_ended = true;
      continue;
    }
    if (a == "-h" || a == "--help" || a == "--help-all") {
      help_ = true;
      help_all_ = help_all_ || a == "--help-all";
      continue;
    }
    std::string name = a, inline_value;
    bool has_inline = false;
    if (size_t eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      name = a.substr(0, eq);
      inline_value = a.substr(eq + 1);
      has_inline = true;
    }
    const Option* option = nullptr;
    for (const Option& o : options_)
      if (o.name == name) option = &o;
    if (!option) {
      std::vector<std::string> names{"--help", "--help-all"};
      for (const Option& o : options_) names.push_back(o.name);
      std::string hint = did_you_mean(name, names);
      throw Error("unknown option " + name + " (" + hint + "vkrt " + command_ + " --help lists the options)");
    }
    if (option->value.empty()) {
      if (has_inline) throw Error("option " + name + " takes no value, got '" + a + "'");
      flags_.insert(name);
    } else if (has_inline) {
      values_[name] = inline_value;
    } else {
      if (i + 1 >= argc) throw Error("option " + name + " needs a value (" + option->value + ")");
      values_[name] = argv[++i];
    }
  }
}

const Option& Args::declared(const std::string& name, bool valued) const {
  for (const Option& o : options_)
    if (o.name == name && o.value.empty() != valued) return o;
  throw std::logic_error("vkrt " + command_ + " reads " + (valued ? "valued option " : "flag ") + name +
                         ", which it does not declare");
}

bool Args::flag(const std::string& name) const {
  declared(name, false);
  return flags_.count(name) != 0;
}

std::optional<std::string> Args::value(const std::string& name) const {
  declared(name, true);
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::value_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

uint32_t Args::uint_or(const std::string& name, uint32_t fallback, uint32_t min, uint32_t max) const {
  auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  unsigned long long n = std::strtoull(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || (*v)[0] == '-' || n < min || n > max)
    throw Error("option " + name + " must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                "], got '" + *v + "'");
  return uint32_t(n);
}

float Args::float_or(const std::string& name, float fallback, float min, float max) const {
  auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  float x = std::strtof(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(x) || x < min || x > max) {
    char range[64];
    std::snprintf(range, sizeof range, "[%g, %g]", double(min), double(max));
    throw Error("option " + name + " must be a number in " + range + ", got '" + *v + "'");
  }
  return x;
}

}  // namespace vkrt::cli
