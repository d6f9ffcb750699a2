# Run the executable on a broken parameter file, once with --validate and
# once as a run, and require for both: exit code 2, a message on stderr that
# names the file and contains the text of the file's "# expect:" line, and no
# output directory left behind.
#   cmake -DEXE=... -DPRM=... -DWORKDIR=... -P check_rejected.cmake
file(STRINGS "${PRM}" _expect_lines REGEX "^# expect: ")
list(GET _expect_lines 0 _expect)
string(REGEX REPLACE "^# expect: " "" _expect "${_expect}")
get_filename_component(_name "${PRM}" NAME)

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
configure_file("${PRM}" "${WORKDIR}/${_name}" COPYONLY)

foreach(_mode "--validate" "")
  execute_process(COMMAND "${EXE}" ${_mode} "${_name}"
    WORKING_DIRECTORY "${WORKDIR}"
    RESULT_VARIABLE _code OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _code EQUAL 2)
    message(FATAL_ERROR "${_name} ${_mode}: exit code ${_code}, expected 2.\n${_out}${_err}")
  endif()
  string(FIND "${_err}" "error in parameter file '${_name}'" _names_file)
  string(FIND "${_err}" "${_expect}" _has_text)
  if(_names_file EQUAL -1 OR _has_text EQUAL -1)
    message(FATAL_ERROR "${_name} ${_mode}: stderr lacks the file name or '${_expect}':\n${_err}")
  endif()
  if(EXISTS "${WORKDIR}/rejected_results")
    message(FATAL_ERROR "${_name} ${_mode}: the output directory was created.")
  endif()
  message(STATUS "${_name} ${_mode}: rejected with exit code 2:\n${_err}")
endforeach()
