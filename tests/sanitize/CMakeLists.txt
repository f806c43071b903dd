# The CPU-side tests under AddressSanitizer + UndefinedBehaviorSanitizer
# (VKRT_SANITIZE; tools/test --sanitize, docs/testing.md): the loaders, the
# CPU builders, the references, the images and the command-line parsing.
# Lavapipe under ASan is not what these check, so the Vulkan tests are left
# out: the test files below are those whose cases need no device, and
# VKRT_CPU_TEST_FILTER leaves out the few cases in them that do. The tests
# run with no Vulkan driver at all (VK_DRIVER_FILES names none), so a case
# that reaches for a device fails here rather than quietly running lavapipe:
# move it to the filter's exclusions, or its file out of the list.
set(VKRT_CPU_TEST_FILES
  test_bsdf.cpp test_camera_path.cpp test_camera_rig.cpp test_cli_options.cpp test_compare.cpp
  test_cpu_bvh.cpp test_embree.cpp test_environment.cpp test_flip.cpp test_fuzz_regressions.cpp
  test_image_io.cpp test_light_distribution.cpp test_loader.cpp test_loader_attributes.cpp
  test_loader_animation.cpp test_loader_skins.cpp test_loader_cli.cpp test_loader_instancing.cpp test_loader_lights.cpp test_loader_materials.cpp test_mesh_files.cpp
  test_procedural.cpp test_progressive.cpp test_reference.cpp test_sampling.cpp)
# The cases in those files that render, trace or build on a device.
set(VKRT_GPU_CASES
  CliOutput.EqualsFormGivesTheSameRender CliOutput.QuietPrintsNothingAndStillWrites
  CliOutput.OutputsAreCheckedBeforeAnyWork CliOutput.ImageExtensionsIgnoreCase
  CliOutput.BuildStatsIsATableWithinTheWidth CliOutput.BenchIsATableAndSkipsSlowReferences
  Framing.RendersKeepTheSceneInsideTheImage CameraFlags.* RaysCommand.*
  LoaderCli.RenderWithoutLightsUsesTheDefaultLight MeshFiles.RenderAPlyAndRefuseAnStl
  ProgressiveSchedule.AccumulatesTheHeadlessRenderBitForBit CliHelp.SizeIsOneOptionEverywhere
  CliOutput.InspectionViewsWritePng CliOutput.AColdCacheSaysWhatItCompiles MeshFiles.NothingToRenderIsAnError)
# The CPU builders' cases on the shared scenes' largest (MetalRoughSpheres-
# NoTextures, about 1M triangles) are left to the main suite, unsanitized:
# under ASan its four builds took 86 s of the 447 s of this suite, and the
# other 20 scenes run the same code.
set(VKRT_SANITIZE_LEFT_TO_THE_SUITE "CpuBvhShared/*MetalRoughSpheresNoTextures*")
list(JOIN VKRT_GPU_CASES ":" gpu_cases)
set(VKRT_CPU_TEST_FILTER "*-${gpu_cases}:${VKRT_SANITIZE_LEFT_TO_THE_SUITE}")

# The helpers (every tests/*.cpp that is not a test_ file) and the entry point.
file(GLOB helpers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../*.cpp)
list(FILTER helpers EXCLUDE REGEX "/test_[^/]*\\.cpp$")
set(sources ${helpers} ${CMAKE_CURRENT_SOURCE_DIR}/../test_main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../test_support.cpp)
foreach(f ${VKRT_CPU_TEST_FILES})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../${f})
    message(FATAL_ERROR "tests/sanitize/CMakeLists.txt lists tests/${f}, which does not exist (renamed?)")
  endif()
  list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/../${f})
endforeach()

vkrt_test_executable(vkrt_cpu_tests ${sources})
target_include_directories(vkrt_cpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

# The sanitizer options (leaks are errors, ...) are compiled into each
# program (sanitizer_defaults.cpp), the vkrt command the tests start too.
target_sources(vkrt_cpu_tests PRIVATE sanitizer_defaults.cpp)
target_sources(vkrt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_defaults.cpp)
# No Vulkan driver (VK_DRIVER_FILES names none; it overrides VK_ICD_FILENAMES).
gtest_discover_tests(vkrt_cpu_tests
  TEST_FILTER "${VKRT_CPU_TEST_FILTER}"
  PROPERTIES ENVIRONMENT "VK_DRIVER_FILES=${CMAKE_CURRENT_BINARY_DIR}/no-vulkan-driver.json"
             SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" LABELS sanitize
  DISCOVERY_TIMEOUT 120)
