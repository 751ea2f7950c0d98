# legged_add_idl_library(NAME IDL_FILES...)
#
# Runs fastddsgen once over all IDL files at build time into
# ${CMAKE_BINARY_DIR}/generated/idl and builds the generated type and
# PubSubType sources into a static library NAME. One command for all files,
# because fastddsgen also regenerates every included file and two commands
# writing the same outputs would race. Nothing generated is committed: the
# IDL files are the only wire contract.
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

function(legged_add_idl_library name)
  set(out_dir ${CMAKE_BINARY_DIR}/generated/idl)
  file(MAKE_DIRECTORY ${out_dir})
  set(outputs)
  set(sources)
  set(idl_abs_list)
  foreach(idl ${ARGN})
    get_filename_component(base ${idl} NAME_WE)
    get_filename_component(idl_abs ${idl} ABSOLUTE)
    list(APPEND idl_abs_list ${idl_abs})
    list(APPEND outputs
      ${out_dir}/${base}.h ${out_dir}/${base}.cxx
      ${out_dir}/${base}PubSubTypes.h ${out_dir}/${base}PubSubTypes.cxx)
    list(APPEND sources ${out_dir}/${base}.cxx ${out_dir}/${base}PubSubTypes.cxx)
  endforeach()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -d ${out_dir}
            -I ${CMAKE_CURRENT_SOURCE_DIR} ${idl_abs_list}
    DEPENDS ${idl_abs_list}
    COMMENT "fastddsgen: generating DDS types from idl/*.idl"
    VERBATIM)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} SYSTEM PUBLIC ${out_dir})
  target_link_libraries(${name} PUBLIC fastrtps fastcdr)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
