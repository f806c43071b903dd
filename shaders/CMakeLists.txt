# Every compute kernel is a row of the kernel table (kernels.cmake),
# compiled to SPIR-V at build time and embedded; the generated
# kernel_table.hpp / kernel_table.cpp give the host one enum and one lookup.
include(kernels.cmake)
set(VKRT_KERNEL_TABLE_HEADER ${CMAKE_BINARY_DIR}/shaders/kernel_table.hpp)
set(VKRT_KERNEL_TABLE_SOURCE ${CMAKE_BINARY_DIR}/shaders/kernel_table.cpp PARENT_SCOPE)
vkrt_write_kernel_table(${VKRT_KERNEL_TABLE_HEADER} ${CMAKE_BINARY_DIR}/shaders/kernel_table.cpp)
get_property(VKRT_SHADER_HEADERS GLOBAL PROPERTY VKRT_KERNEL_HEADERS)
add_custom_target(vkrt_shader_headers DEPENDS ${VKRT_SHADER_HEADERS})
add_library(vkrt_shaders INTERFACE)
target_include_directories(vkrt_shaders INTERFACE ${CMAKE_BINARY_DIR}/shaders)
add_dependencies(vkrt_shaders vkrt_shader_headers)
