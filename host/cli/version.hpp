// The version and the git revision vkrt was built from (cmake/GitRevision.cmake).
#pragma once

namespace vkrt::cli {

extern const char* const VERSION;       // the project's version (CMakeLists.txt)
extern const char* const GIT_REVISION;  // `git describe --always --dirty`, or "unknown"

}  // namespace vkrt::cli
