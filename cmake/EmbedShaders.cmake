# vkrt_embed_shader(TARGET_LIST name source.comp)
# Compiles a GLSL compute shader to SPIR-V at build time with glslangValidator
# and writes it as a C array header (<name>.spv.h, array <name>_spv) into the
# build tree. The depfile makes an edit of any included header rebuild it.
function(vkrt_embed_shader out_list name source)
  set(header ${CMAKE_BINARY_DIR}/shaders/${name}.spv.h)
  set(depfile ${CMAKE_BINARY_DIR}/shaders/${name}.d)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.2 -V --quiet
            -I${CMAKE_SOURCE_DIR}/shaders/shared -I${CMAKE_SOURCE_DIR}/shaders/lib
            --vn ${name}_spv --depfile ${depfile} -o ${header} ${source}
    MAIN_DEPENDENCY ${source}
    DEPFILE ${depfile}
    COMMENT "glslang ${name}"
    VERBATIM)
  set(${out_list} ${${out_list}} ${header} PARENT_SCOPE)
endfunction()
