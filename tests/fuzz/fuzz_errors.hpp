// What a fuzz target accepts from the code it drives: success, or one
// vkrt::Error (a malformed input, reported). Any other exception breaks the
// library's contract (check.hpp: library code throws vkrt::Error) and
// aborts, so that libFuzzer saves the input; so does a failed internal
// CHECK, which the targets make abort where it fails (abort_on_check.cpp).
#pragma once
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "check.hpp"

namespace vkrt::fuzz {

template <class F>
void expect_clean(F&& f) {
  try {
    f();
  } catch (const Error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: an exception other than vkrt::Error: %s\n", e.what());
    std::abort();
  }
}

}  // namespace vkrt::fuzz
