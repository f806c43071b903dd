cmake_minimum_required(VERSION 3.20)
project(vkrt VERSION 0.10.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The host references equal the GPU passes bit for bit: no fused
# multiply-add contraction, whatever -march a build adds (docs/bvh.md).
add_compile_options(-ffp-contract=off)
include(cmake/Sanitize.cmake)  # VKRT_SANITIZE, VKRT_FUZZ: build-sanitize/ (docs/testing.md)

find_package(Vulkan REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_path(TINYGLTF_INCLUDE tiny_gltf.h REQUIRED)
find_path(STB_INCLUDE stb_image.h PATHS /usr/include/stb REQUIRED)
find_path(GLM_INCLUDE glm/glm.hpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tinyexr REQUIRED)  # Debian libtinyexr-dev: EXR image files
find_package(tinyobjloader REQUIRED)  # Debian libtinyobjloader-dev: Wavefront OBJ scenes

include(cmake/EmbedShaders.cmake)
add_subdirectory(shaders)

# The default scene, embedded so that `vkrt render` needs no path.
set(VKRT_DEFAULT_SCENE ${CMAKE_SOURCE_DIR}/scenes/cornell_box.gltf)
set(VKRT_DEFAULT_SCENE_HEADER ${CMAKE_BINARY_DIR}/generated/default_scene_data.h)
add_custom_command(
  OUTPUT ${VKRT_DEFAULT_SCENE_HEADER}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${VKRT_DEFAULT_SCENE} -DOUTPUT=${VKRT_DEFAULT_SCENE_HEADER}
          -DNAME=default_scene_gltf -P ${CMAKE_SOURCE_DIR}/cmake/EmbedFile.cmake
  DEPENDS ${VKRT_DEFAULT_SCENE} ${CMAKE_SOURCE_DIR}/cmake/EmbedFile.cmake
  COMMENT "embed default scene")
add_custom_target(vkrt_default_scene DEPENDS ${VKRT_DEFAULT_SCENE_HEADER})

# ---- vkrt_core: everything but the command line, the benchmarks and the references
file(GLOB_RECURSE VKRT_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/host/*.cpp)
list(FILTER VKRT_CORE_SOURCES EXCLUDE REGEX "/host/(cli|view|ref)/")
# ---- vkrt_bench: the benchmark and reference code: the double-precision
# reference BVH, the brute force, Embree, the numerics' hard cases, the CPU
# mirror renderer, the bench's rays, the radix sort's benchmark, and the
# bench commands' parts (cli/bench_*, build_measure). The commands and the
# tests link it; nothing in vkrt_core does.
set(VKRT_BENCH_SOURCES
  ${CMAKE_SOURCE_DIR}/host/render/bench_rays.cpp ${CMAKE_SOURCE_DIR}/host/render/cpu_render.cpp
  ${CMAKE_SOURCE_DIR}/host/render/cpu_surface.cpp ${CMAKE_SOURCE_DIR}/host/gpu/radix_sort_bench.cpp
  ${CMAKE_SOURCE_DIR}/host/cli/build_measure.cpp)
file(GLOB VKRT_REF_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/host/ref/*.cpp ${CMAKE_SOURCE_DIR}/host/cli/bench_*.cpp)
list(APPEND VKRT_BENCH_SOURCES ${VKRT_REF_SOURCES})
list(REMOVE_ITEM VKRT_CORE_SOURCES ${VKRT_BENCH_SOURCES})
# Embree 3 (Debian: libembree-dev), the CPU reference of `vkrt bench`: only
# when found (VKRT_HAVE_EMBREE). find_path/find_library rather than
# find_package(embree): the package's config file requires TBB's CMake files,
# which may be absent.
find_path(EMBREE3_INCLUDE_DIR embree3/rtcore.h)
find_library(EMBREE3_LIBRARY embree3)
if(EMBREE3_INCLUDE_DIR AND EMBREE3_LIBRARY)
  message(STATUS "Embree 3: ${EMBREE3_LIBRARY}; vkrt bench compares with it")
else()
  message(STATUS "Embree 3 not found (Debian package libembree-dev): vkrt bench skips it")
  list(FILTER VKRT_BENCH_SOURCES EXCLUDE REGEX "/host/ref/embree_reference.cpp")
endif()
add_library(vkrt_core STATIC ${VKRT_CORE_SOURCES} ${VKRT_KERNEL_TABLE_SOURCE})
target_include_directories(vkrt_core PUBLIC
  ${CMAKE_SOURCE_DIR}/host ${CMAKE_SOURCE_DIR}/shaders/shared
  ${TINYGLTF_INCLUDE} ${STB_INCLUDE} ${GLM_INCLUDE})
target_link_libraries(vkrt_core PUBLIC Vulkan::Vulkan Threads::Threads
  nlohmann_json::nlohmann_json vkrt_shaders)
target_link_libraries(vkrt_core PRIVATE tinyexr::tinyexr tinyobjloader::tinyobjloader)
target_include_directories(vkrt_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(vkrt_core vkrt_default_scene)
target_compile_definitions(vkrt_core PUBLIC GLM_FORCE_XYZW_ONLY)
target_compile_options(vkrt_core PRIVATE -Wall -Wextra -Wno-missing-field-initializers)

add_library(vkrt_bench STATIC ${VKRT_BENCH_SOURCES})
target_link_libraries(vkrt_bench PUBLIC vkrt_core)
if(EMBREE3_INCLUDE_DIR AND EMBREE3_LIBRARY)
  target_compile_definitions(vkrt_bench PUBLIC VKRT_HAVE_EMBREE)
  target_include_directories(vkrt_bench PRIVATE ${EMBREE3_INCLUDE_DIR})
  target_link_libraries(vkrt_bench PUBLIC ${EMBREE3_LIBRARY})
endif()
target_compile_options(vkrt_bench PRIVATE -Wall -Wextra -Wno-missing-field-initializers)

# ---- vkrt_view: the windowed front end (GLFW + Dear ImGui) -----------------
# Kept out of vkrt_core and the test binary: only the vkrt command links it.
# Dear ImGui from Debian's libimgui-dev (1.86): headers in /usr/include/imgui,
# the core and the GLFW and Vulkan backends in libimgui.a.
find_package(glfw3 REQUIRED)
find_path(IMGUI_INCLUDE imgui.h PATHS /usr/include/imgui REQUIRED)
find_library(IMGUI_LIBRARY NAMES libimgui.a imgui REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)  # libimgui.a uses Debian's libstb (stb_truetype, stb_rect_pack)
file(GLOB VKRT_VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/host/view/*.cpp)
add_library(vkrt_view STATIC ${VKRT_VIEW_SOURCES})
target_include_directories(vkrt_view PRIVATE ${IMGUI_INCLUDE})
target_link_libraries(vkrt_view PUBLIC vkrt_core glfw ${IMGUI_LIBRARY} ${STB_LIBRARY})
target_compile_options(vkrt_view PRIVATE -Wall -Wextra -Wno-missing-field-initializers)

# ---- the vkrt command ------------------------------------------------------
# The commands are a library, so that the tests can compare each command's
# --help with what its parser accepts; main.cpp dispatches, and cmd_view.cpp
# (the only command that needs GLFW and ImGui) stays with it in the binary.
set(VKRT_REVISION_CPP ${CMAKE_BINARY_DIR}/generated/git_revision.cpp)
add_custom_target(vkrt_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${VKRT_REVISION_CPP} -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${VKRT_REVISION_CPP}
  COMMENT "git revision for vkrt --version")
file(GLOB VKRT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/host/cli/*.cpp)
list(REMOVE_ITEM VKRT_CLI_SOURCES ${CMAKE_SOURCE_DIR}/host/cli/main.cpp ${CMAKE_SOURCE_DIR}/host/cli/cmd_view.cpp
     ${VKRT_BENCH_SOURCES})
add_library(vkrt_cli STATIC ${VKRT_CLI_SOURCES} ${VKRT_REVISION_CPP})
add_dependencies(vkrt_cli vkrt_revision)
target_link_libraries(vkrt_cli PUBLIC vkrt_bench vkrt_core)
target_compile_options(vkrt_cli PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
add_executable(vkrt host/cli/main.cpp host/cli/cmd_view.cpp)
target_link_libraries(vkrt PRIVATE vkrt_cli vkrt_view)
target_compile_options(vkrt PRIVATE -Wall -Wextra -Wno-missing-field-initializers)

# ---- install: `cmake --install build --prefix P` puts the command in
# P/bin and the README and user and development pages (with their images)
# in P/share/doc/vkrt; tools/package makes a Debian package of that.
include(GNUInstallDirs)
install(TARGETS vkrt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

# ---- tests -----------------------------------------------------------------
option(VKRT_BUILD_TESTS "Build the ctest suite" ON)
if(VKRT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VKRT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
