# vkrt-reference-builds: our GPU LBVH build against the reference builds a
# user compares it with (the Vulkan driver's acceleration structure build and
# Embree 3), on the same machine in one run. Built only when Embree 3 is
# found (Debian: libembree-dev); without it nothing here is built.
# find_path/find_library rather than find_package(embree): the package's
# config file requires TBB's CMake files, which may be absent.
find_path(EMBREE3_INCLUDE_DIR embree3/rtcore.h)
find_library(EMBREE3_LIBRARY embree3)
if(NOT EMBREE3_INCLUDE_DIR OR NOT EMBREE3_LIBRARY)
  message(STATUS "Embree 3 not found (Debian package libembree-dev): vkrt-reference-builds is not built")
  return()
endif()
message(STATUS "Embree 3: ${EMBREE3_LIBRARY}; building vkrt-reference-builds")

add_executable(vkrt-reference-builds
  ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/embree_build.cpp)
target_include_directories(vkrt-reference-builds PRIVATE ${EMBREE3_INCLUDE_DIR})
target_link_libraries(vkrt-reference-builds PRIVATE vkrt_core ${EMBREE3_LIBRARY})
target_compile_options(vkrt-reference-builds PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
