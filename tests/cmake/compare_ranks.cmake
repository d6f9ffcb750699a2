# Run the same scene on 1 and on 2 MPI ranks and require identical
# statistics tables (numdiff with the harness's tolerances).
#   cmake -DEXE=... -DMPIEXEC=... -DNUMDIFF=... -DPRM=... -DWORKDIR=... -P compare_ranks.cmake
file(REMOVE_RECURSE "${WORKDIR}")
foreach(_ranks 1 2)
  file(MAKE_DIRECTORY "${WORKDIR}/ranks${_ranks}")
  execute_process(COMMAND "${MPIEXEC}" -n ${_ranks} --oversubscribe "${EXE}" "${PRM}"
    WORKING_DIRECTORY "${WORKDIR}/ranks${_ranks}"
    RESULT_VARIABLE _code OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _code EQUAL 0)
    message(FATAL_ERROR "run on ${_ranks} ranks failed (${_code}):\n${_out}${_err}")
  endif()
  file(GLOB_RECURSE _tables "${WORKDIR}/ranks${_ranks}/*/statistics")
  list(LENGTH _tables _n)
  if(NOT _n EQUAL 1)
    message(FATAL_ERROR "run on ${_ranks} ranks: expected one statistics file, found ${_n}")
  endif()
  set(_table${_ranks} ${_tables})
endforeach()
file(READ "${_table1}" _content)
string(REGEX MATCHALL "\n[0-9]" _rows "${_content}")
list(LENGTH _rows _n_rows)
if(_n_rows LESS 2)
  message(FATAL_ERROR "the statistics table has fewer than two rows:\n${_content}")
endif()
execute_process(COMMAND "${NUMDIFF}" -a 1e-12 -r 1e-10 -s " \t\n" "${_table1}" "${_table2}"
  RESULT_VARIABLE _code OUTPUT_VARIABLE _out)
if(NOT _code EQUAL 0)
  message(FATAL_ERROR "statistics differ between 1 and 2 ranks:\n${_out}")
endif()
message(STATUS "${_n_rows} rows of statistics agree on 1 and 2 ranks")
