// The fuzz targets' own vkrt::fail_check (check.hpp), linked into each
// target instead of host/check.cpp's (an object file's definition comes
// before the library's, so the linker never takes check.cpp.o, which
// holds nothing else): a CHECK that fails is a bug in vkrt, not a
// malformed input, so it aborts where it fails, with its stack, instead of
// throwing the vkrt::Error that the targets accept. Matching the message
// instead would not do: the loaders' messages quote the input, and
// libFuzzer soon writes "internal check failed" into it.
#include <cstdio>
#include <cstdlib>

#include "check.hpp"

namespace vkrt {

void fail_check(const char* expr, const char* file, int line, const std::string& msg) {
  std::fprintf(stderr, "fuzz: internal check failed: %s at %s:%d%s%s\n", expr, file, line, msg.empty() ? "" : ": ",
               msg.c_str());
  std::abort();
}

}  // namespace vkrt
