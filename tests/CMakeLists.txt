find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB VKRT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vkrt_tests ${VKRT_TEST_SOURCES})
target_link_libraries(vkrt_tests PRIVATE vkrt_core GTest::gtest)
target_compile_definitions(vkrt_tests PRIVATE
  VKRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  VKRT_SHARED_SCENES="${CMAKE_SOURCE_DIR}/../shared/scenes"
  VKRT_BINARY="$<TARGET_FILE:vkrt>")
add_dependencies(vkrt_tests vkrt)
# Tests run with the validation layers on; any validation message fails them.
gtest_discover_tests(vkrt_tests
  PROPERTIES ENVIRONMENT "VKRT_VALIDATION=1"
  DISCOVERY_TIMEOUT 60)
