# fastddsgen_generate(OUT_SOURCES_VAR IDL_ROOT idl...)
# Runs fastddsgen on each .idl (path relative to IDL_ROOT) at build time, case sensitive
# as ROS 2 IDL is (a field "pose" of type "Pose"), keeping the
# module folders, and returns the generated .cxx files in OUT_SOURCES_VAR.
find_program(FASTDDSGEN fastddsgen REQUIRED)

function(fastddsgen_generate out_var idl_root)
  set(sources)
  foreach(idl IN LISTS ARGN)
    get_filename_component(dir ${idl} DIRECTORY)
    get_filename_component(name ${idl} NAME_WE)
    set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/${dir})
    set(generated
      ${out_dir}/${name}.h ${out_dir}/${name}.cxx
      ${out_dir}/${name}PubSubTypes.h ${out_dir}/${name}PubSubTypes.cxx)
    add_custom_command(
      OUTPUT ${generated}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
      COMMAND ${FASTDDSGEN} -replace -typeros2 -cs -I ${idl_root} -d ${out_dir}
              ${idl_root}/${idl}
      DEPENDS ${idl_root}/${idl}
      COMMENT "fastddsgen ${idl}"
      VERBATIM)
    list(APPEND sources ${out_dir}/${name}.cxx ${out_dir}/${name}PubSubTypes.cxx)
  endforeach()
  set(${out_var} ${sources} PARENT_SCOPE)
endfunction()
