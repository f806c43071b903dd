# Every compute shader under shaders/ is compiled and embedded; the name of
# the array is the file name without extension (trace.comp -> trace_spv).
file(GLOB VKRT_SHADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
set(VKRT_SHADER_HEADERS)
foreach(src ${VKRT_SHADER_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  vkrt_embed_shader(VKRT_SHADER_HEADERS ${name} ${src})
endforeach()
add_custom_target(vkrt_shader_headers DEPENDS ${VKRT_SHADER_HEADERS})
add_library(vkrt_shaders INTERFACE)
target_include_directories(vkrt_shaders INTERFACE ${CMAKE_BINARY_DIR}/shaders)
add_dependencies(vkrt_shaders vkrt_shader_headers)
