# The libFuzzer targets (VKRT_FUZZ; tools/fuzz runs them, docs/testing.md):
# fuzz_gltf (glTF and GLB bytes), fuzz_texture (a glTF texture's encoded
# image), fuzz_image (the image file readers), fuzz_mesh (OBJ and PLY), and
# vkrt_fuzz_seeds, which writes their seed corpus from what the tests make.
set(VKRT_FUZZ_TARGETS fuzz_gltf fuzz_texture fuzz_image fuzz_mesh)

add_library(vkrt_fuzz_support STATIC scene_invariants.cpp textured_glb.cpp)
target_link_libraries(vkrt_fuzz_support PUBLIC vkrt_core)

foreach(target ${VKRT_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp abort_on_check.cpp ${CMAKE_SOURCE_DIR}/tests/sanitize/sanitizer_defaults.cpp)
  target_link_libraries(${target} PRIVATE vkrt_fuzz_support)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The hostile-input corpus of the test suite (gtest-free) seeds the glTF,
# mesh and image targets.
add_executable(vkrt_fuzz_seeds write_seeds.cpp ${CMAKE_SOURCE_DIR}/tests/hostile_corpus.cpp)
target_include_directories(vkrt_fuzz_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(vkrt_fuzz_seeds PRIVATE vkrt_fuzz_support)
target_compile_definitions(vkrt_fuzz_seeds PRIVATE
  VKRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" VKRT_SHARED_SCENES="${CMAKE_SOURCE_DIR}/../shared/scenes")
add_custom_target(vkrt_fuzz DEPENDS ${VKRT_FUZZ_TARGETS} vkrt_fuzz_seeds)
