# Sanitizer and fuzzing builds (docs/testing.md, "Sanitizers and fuzzing").
#
#   VKRT_SANITIZE=ON  every target with AddressSanitizer + UndefinedBehaviorSanitizer
#                     (any undefined behaviour aborts: -fno-sanitize-recover);
#                     the CPU-side tests become their own executable (tests/sanitize).
#   VKRT_FUZZ=ON      also the libFuzzer targets of tests/fuzz and coverage
#                     instrumentation of all code, so that one build folder
#                     (build-sanitize/, made by tools/test --sanitize and
#                     tools/fuzz) serves both. Clang only; implies VKRT_SANITIZE.
#
# Included by the top CMakeLists.txt before any target, so that every
# target (vkrt_core, the command, the tests) gets the flags.
option(VKRT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VKRT_FUZZ "Build the libFuzzer targets (clang only; implies VKRT_SANITIZE)" OFF)

if(VKRT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR
      "VKRT_FUZZ=ON needs clang for libFuzzer, but the C++ compiler is ${CMAKE_CXX_COMPILER_ID} "
      "(${CMAKE_CXX_COMPILER}). Configure a fresh build folder with CXX=clang++ "
      "(Debian packages clang and libclang-rt-14-dev), e.g. "
      "CXX=clang++ cmake -S . -B build-sanitize -G Ninja -DVKRT_FUZZ=ON")
  endif()
  set(VKRT_SANITIZE ON CACHE BOOL "" FORCE)
endif()

if(VKRT_SANITIZE)
  message(STATUS "VKRT_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer; VKRT_FUZZ: ${VKRT_FUZZ}")
  # -O1: sanitizer reports stay readable and the build is much faster than
  # -O3 (it comes after the build type's -O3, and the last -O wins); line
  # tables are enough for file:line in the reports, and cheap to build.
  add_compile_options(-O1 -fno-omit-frame-pointer
                      -fsanitize=address,undefined -fno-sanitize-recover=undefined
                      $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
  add_link_options(-fsanitize=address,undefined)
  if(VKRT_FUZZ)
    # Coverage for libFuzzer in all code; the runtime comes with the fuzz
    # targets' -fsanitize=fuzzer (elsewhere ASan's weak hooks stand in).
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()
