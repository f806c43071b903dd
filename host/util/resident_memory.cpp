#include "util/resident_memory.hpp"

#include <cstdio>

#include <unistd.h>

namespace vkrt {

uint64_t resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long size = 0, resident = 0;
  const int n = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  const long page = sysconf(_SC_PAGESIZE);
  return n == 2 && page > 0 ? resident * uint64_t(page) : 0;
}

}  // namespace vkrt
