find_package(GTest REQUIRED)
include(GoogleTest)
# A test program over SOURCES: the libraries, and where the tests find the
# sources, the shared scenes and the vkrt command.
function(vkrt_test_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vkrt_cli vkrt_core GTest::gtest)
  target_compile_definitions(${name} PRIVATE
    VKRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    VKRT_SHARED_SCENES="${CMAKE_SOURCE_DIR}/../shared/scenes"
    VKRT_BINARY="$<TARGET_FILE:vkrt>")
  add_dependencies(${name} vkrt)
  # The test programs at -O1 (the libraries they test keep the build
  # type's -O3; a Debug build keeps its -O0): GoogleTest's and
  # nlohmann/json's templates make the test files half of a cold build's
  # CPU time (CI, tools/test on a fresh clone), and -O1 compiled them in
  # 310 s of CPU time against 375 s; the tests' own code is set-up and
  # comparisons, not what the benchmarks time. IEEE arithmetic is the same
  # at every -O (no -ffast-math; -ffp-contract=off).
  target_compile_options(${name} PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O1>)
endfunction()

if(VKRT_SANITIZE)  # the CPU-side tests only, under ASan + UBSan (sanitize/CMakeLists.txt)
  add_subdirectory(sanitize)
  return()
endif()

file(GLOB VKRT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
vkrt_test_executable(vkrt_tests ${VKRT_TEST_SOURCES})
# Tests run with the validation layers on; any validation message fails them.
# A test that calls GTEST_SKIP (no shared scenes, no display, no ray query)
# is reported by ctest as skipped, with its reason in the output.
gtest_discover_tests(vkrt_tests
  PROPERTIES ENVIRONMENT "VKRT_VALIDATION=1" SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
  DISCOVERY_TIMEOUT 60)
