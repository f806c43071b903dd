// A small command-line parser: positional arguments and --name VALUE / --flag
// options; unknown options are errors naming them.
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace vkrt::cli {

class Args {
 public:
  // `valued`: options taking a value (e.g. "--width", "-o"); `flags`: boolean options.
  Args(int argc, char** argv, int first, std::set<std::string> valued, std::set<std::string> flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool flag(const std::string& name) const { return flags_.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  uint32_t uint_or(const std::string& name, uint32_t fallback, uint32_t min, uint32_t max) const;
  // A finite number in [min, max].
  float float_or(const std::string& name, float fallback, float min, float max) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

}  // namespace vkrt::cli
