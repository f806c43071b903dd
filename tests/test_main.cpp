// Test entry point. ctest runs one test case per process; if the Vulkan
// validation layers reported anything during it, the process fails.
#include <cstdio>

#include <gtest/gtest.h>

#include "test_support.hpp"

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  int result = RUN_ALL_TESTS();
  auto messages = vkrt::test::take_all_validation_messages();
  vkrt::test::destroy_contexts();
  if (!messages.empty()) {
    std::fprintf(stderr, "FAILED: %zu Vulkan validation message(s):\n", messages.size());
    for (const auto& m : messages) std::fprintf(stderr, "  %s\n", m.c_str());
    return 1;
  }
  return result;
}
