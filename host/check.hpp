// Three levels of checks (see ../shared/STYLE.md): VK_CHECK for Vulkan
// results, CHECK for invariants (always on), DCHECK for hot loops (debug).
// Library code throws vkrt::Error; only the CLI prints and exits.
#pragma once
#include <stdexcept>
#include <string>

namespace vkrt {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail_check(const char* expr, const char* file, int line, const std::string& msg);

}  // namespace vkrt

#define CHECK(cond)                                                  \
  do {                                                               \
    if (!(cond)) ::vkrt::fail_check(#cond, __FILE__, __LINE__, {});  \
  } while (0)
#define CHECK_MSG(cond, msg)                                          \
  do {                                                                \
    if (!(cond)) ::vkrt::fail_check(#cond, __FILE__, __LINE__, msg);  \
  } while (0)
#ifdef NDEBUG
#define DCHECK(cond) ((void)0)
#else
#define DCHECK(cond) CHECK(cond)
#endif
