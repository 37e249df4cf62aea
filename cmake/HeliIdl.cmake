# heli_idl_library(<target> IDL <file.idl>...): runs fastddsgen (2.3, Debian 12) on each IDL file
# at build time into the build tree and compiles the generated sources into a STATIC library.
# fastddsgen writes four files per IDL: <name>.h, <name>.cxx, <name>PubSubTypes.h and
# <name>PubSubTypes.cxx. Generated code is not ours: no heli_target_warnings, and the include
# directory is SYSTEM so that our strict targets do not warn on the generated headers.
find_program(HELI_FASTDDSGEN fastddsgen REQUIRED)

function(heli_idl_library target)
  cmake_parse_arguments(I "" "" "IDL" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/${target}_generated)
  file(MAKE_DIRECTORY ${out_dir})
  set(sources)
  foreach(idl IN LISTS I_IDL)
    get_filename_component(idl_abs ${idl} ABSOLUTE)
    get_filename_component(name ${idl} NAME_WE)
    set(outputs
      ${out_dir}/${name}.h
      ${out_dir}/${name}.cxx
      ${out_dir}/${name}PubSubTypes.h
      ${out_dir}/${name}PubSubTypes.cxx)
    add_custom_command(
      OUTPUT ${outputs}
      COMMAND ${HELI_FASTDDSGEN} -replace -d ${out_dir} ${idl_abs}
      DEPENDS ${idl_abs}
      COMMENT "fastddsgen ${name}.idl"
      VERBATIM)
    list(APPEND sources ${outputs})
  endforeach()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} SYSTEM PUBLIC ${out_dir})
  target_link_libraries(${target} PUBLIC fastrtps fastcdr)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
