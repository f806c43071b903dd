// The process's resident memory (Linux /proc/self/statm), for figures: on
// lavapipe the device's memory is the process's too. 0 where unknown.
#pragma once
#include <cstdint>

namespace vkrt {

uint64_t resident_bytes();

}  // namespace vkrt
