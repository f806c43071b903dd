#include "cli/args.hpp"

#include <cmath>
#include <cstdio>

#include <cstdlib>

#include "check.hpp"

namespace vkrt::cli {

Args::Args(int argc, char** argv, int first, std::set<std::string> valued, std::set<std::string> flags) {
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-') {
      if (valued.count(a)) {
        if (i + 1 >= argc) throw Error("option " + a + " needs a value");
        values_[a] = argv[++i];
      } else if (flags.count(a)) {
        flags_.insert(a);
      } else {
        throw Error("unknown option " + a);
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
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
