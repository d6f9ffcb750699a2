# Run the executable on a valid parameter file whose run cannot finish and
# require: exit code 1, a message on stderr that contains the text of the
# file's "# expect:" line and names the file of the last good state, that
# file on disk, and a statistics table with the steps done before the fault.
#   cmake -DEXE=... -DPRM=... -DWORKDIR=... -P check_failed_run.cmake
file(STRINGS "${PRM}" _expect_lines REGEX "^# expect: ")
list(GET _expect_lines 0 _expect)
string(REGEX REPLACE "^# expect: " "" _expect "${_expect}")
get_filename_component(_name "${PRM}" NAME)

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
configure_file("${PRM}" "${WORKDIR}/${_name}" COPYONLY)

execute_process(COMMAND "${EXE}" "${_name}"
  WORKING_DIRECTORY "${WORKDIR}"
  RESULT_VARIABLE _code OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
if(NOT _code EQUAL 1)
  message(FATAL_ERROR "${_name}: exit code ${_code}, expected 1.\n${_out}${_err}")
endif()
string(FIND "${_err}" "${_expect}" _has_text)
if(_has_text EQUAL -1)
  message(FATAL_ERROR "${_name}: stderr lacks '${_expect}':\n${_err}")
endif()
string(REGEX MATCH "is in '([^']+)'" _match "${_err}")
if(NOT _match OR NOT EXISTS "${WORKDIR}/${CMAKE_MATCH_1}")
  message(FATAL_ERROR "${_name}: the last good state '${CMAKE_MATCH_1}' is not on disk:\n${_err}")
endif()
file(STRINGS "${WORKDIR}/failing_results/statistics" _rows REGEX "^[0-9]")
list(LENGTH _rows _n_rows)
if(_n_rows LESS 1)
  message(FATAL_ERROR "${_name}: the statistics hold no step.")
endif()
message(STATUS "${_name}: stopped with exit code 1, ${_n_rows} step(s) in the statistics, last good state ${CMAKE_MATCH_1}:\n${_err}")
