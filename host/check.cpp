#include "check.hpp"

#include <sstream>

namespace vkrt {

void fail_check(const char* expr, const char* file, int line, const std::string& msg) {
  std::ostringstream s;
  s << "internal check failed: " << expr << " at " << file << ":" << line;
  if (!msg.empty()) s << ": " << msg;
  throw Error(s.str());
}

}  // namespace vkrt
