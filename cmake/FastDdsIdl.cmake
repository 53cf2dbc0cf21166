# usv_generate_idl(TARGET <lib> IDL_ROOT <dir> FILES <pkg/msg/Name.idl>...)
#
# Runs fastddsgen once per IDL file at build time and compiles the generated type
# support into one static library. Each file is generated into a folder that mirrors
# its package path (build/idl_gen/<pkg>/msg/), so a generated header's
# `#include "builtin_interfaces/msg/Time.h"` resolves against one include root.
# fastddsgen also writes code for every IDL a file includes; only the file's own
# outputs are compiled, so each type is compiled exactly once.
find_program(FASTDDSGEN fastddsgen REQUIRED)

function(usv_generate_idl)
  cmake_parse_arguments(ARG "" "TARGET;IDL_ROOT" "FILES" ${ARGN})
  set(gen_root "${CMAKE_BINARY_DIR}/idl_gen")
  set(sources "")
  set(all_outputs "")
  set(all_idl "")
  # fastddsgen writes each preprocessed file to <temp dir>/<Name>.idl.cc, /tmp by default:
  # two builds on one machine (worktrees, CI jobs) running it at once read each other's half
  # written Time.idl.cc ("mismatched input '<EOF>'", then a NullPointerException), so each
  # build directory gets its own.
  set(tmp_dir "${gen_root}/tmp")
  set(commands COMMAND ${CMAKE_COMMAND} -E make_directory "${tmp_dir}")
  foreach(rel IN LISTS ARG_FILES)
    get_filename_component(rel_dir "${rel}" DIRECTORY)
    get_filename_component(name "${rel}" NAME_WE)
    set(out_dir "${gen_root}/${rel_dir}")
    list(APPEND all_outputs
      "${out_dir}/${name}.cxx" "${out_dir}/${name}.h"
      "${out_dir}/${name}PubSubTypes.cxx" "${out_dir}/${name}PubSubTypes.h")
    list(APPEND all_idl "${ARG_IDL_ROOT}/${rel}")
    list(APPEND commands
      COMMAND ${CMAKE_COMMAND} -E make_directory "${out_dir}"
      COMMAND ${FASTDDSGEN} -cs -typeros2 -replace -t "${tmp_dir}" -I "${ARG_IDL_ROOT}" -d "${out_dir}"
              "${ARG_IDL_ROOT}/${rel}" > "${out_dir}/${name}.fastddsgen.log")
    list(APPEND sources "${out_dir}/${name}.cxx" "${out_dir}/${name}PubSubTypes.cxx")
  endforeach()
  # One command runs fastddsgen for every file, one after another, before anything is
  # compiled: generating Pose.idl rewrites the Quaternion.h it includes, so two
  # fastddsgen runs at once (or one beside a compile) could leave a truncated header
  # (seen in fresh -j2 builds). Every IDL is also a dependency of every output: an edit
  # to an included type must regenerate its users too.
  add_custom_command(
    OUTPUT ${all_outputs}
    ${commands}
    DEPENDS ${all_idl}
    COMMENT "fastddsgen: the IDL files of ${ARG_TARGET}"
    VERBATIM)
  add_library(${ARG_TARGET} STATIC ${sources})
  target_include_directories(${ARG_TARGET} PUBLIC "${gen_root}")
  target_link_libraries(${ARG_TARGET} PUBLIC fastrtps fastcdr)
  # Generated code is not ours to lint or warn about.
  target_compile_options(${ARG_TARGET} PRIVATE -w)
  set_target_properties(${ARG_TARGET} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
