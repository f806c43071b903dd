// The command-line parser: positional arguments, `--name VALUE`,
// `--name=VALUE` and `--flag`, for exactly the options a Command declares
// (options.hpp); `--` ends the options. Unknown options are errors naming
// them; `-h` and `--help` ask for the command's help, `--help-all` for
// all of it (the advanced options too).
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cli/options.hpp"

namespace vkrt::cli {

class Args {
 public:
  // argv[first...] against `command`'s options.
  Args(int argc, char** argv, int first, const Command& command);

  bool help() const { return help_; }
  bool help_all() const { return help_all_; }  // --help-all: help with the advanced options
  const std::vector<std::string>& positional() const { return positional_; }
  // Reading an option the command does not declare is a programming
  // error (std::logic_error), so every option read is one --help lists.
  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  uint32_t uint_or(const std::string& name, uint32_t fallback, uint32_t min, uint32_t max) const;
  // A finite number in [min, max].
  float float_or(const std::string& name, float fallback, float min, float max) const;

 private:
  const Option& declared(const std::string& name, bool valued) const;

  std::string command_;
  std::vector<Option> options_;
  bool help_ = false, help_all_ = false;
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

}  // namespace vkrt::cli
