// What a command accepts, declared once: the parser (args.hpp) accepts
// exactly these options and `vkrt CMD --help` prints exactly these, each
// with its value, its default, its unit and its allowed values.
#pragma once
#include <string>
#include <vector>

namespace vkrt::cli {

struct Option {
  std::string name;      // "--width" or "-o"
  std::string value;     // the value's placeholder ("W", "FILE"); empty for a flag
  std::string help;      // what it does, its unit and allowed values
  std::string fallback;  // the default as printed; empty: none (an absent value means what `help` says)
  bool advanced = false; // for measuring and development: listed by --help-all only
};

struct Command {
  std::string name;      // "render"
  std::string operands;  // after "vkrt NAME": "[SCENE] [options]"
  std::string summary;   // one short line, for `vkrt help`
  std::string details;   // paragraphs printed after the usage line (may be empty)
  std::vector<Option> options;
  std::string footer;    // printed after the options (keys, exit codes; may be empty)
};

// Option groups several commands share; their defaults come from the code
// that applies them, so help cannot drift from behaviour.
std::vector<Option> device_option_group();  // --device, --validation
std::vector<Option> load_option_group();    // --allow-external-paths, --strict, --time, --animation, --allow-empty
// --tri-test, --box-test: the traversal's ray/triangle and ray/box tests (trace, render, bench).
std::vector<Option> intersect_option_group();
std::vector<Option> render_option_group();  // render_options.hpp's options
std::vector<Option> quiet_option();         // --quiet (common.hpp apply_quiet)
// --grid-lambda, --grid-build, --octree-leaf, --octree-depth (common.hpp structure_options);
// with `structure`, also --structure S (the default: bvh).
std::vector<Option> structure_option_group(bool structure = true);
// `a` followed by `b`.
std::vector<Option> operator+(std::vector<Option> a, const std::vector<Option>& b);

// "a,b,c" as "a, b, c", for help texts.
std::string spaced_list(const std::string& comma_list);

// `options` with every one marked advanced.
std::vector<Option> advanced(std::vector<Option> options);

// `vkrt CMD --help`: usage, details, one line per everyday option with its
// default, a line naming --help-all when advanced options exist, footer.
// With `all` (--help-all), the advanced options follow under their heading.
std::string help_text(const Command& command, bool all = false);
// Prints help_text to stdout; returns 0, the exit code of `--help`.
int print_help(const Command& command, bool all = false);

}  // namespace vkrt::cli
