# Run the same scene on 1 and on 2 MPI ranks and require the same
# statistics tables: identical (numdiff to relative 1e-10) by default, or
# to RELATIVE_TOLERANCE with the columns EXCLUDE_FIELDS (a numdiff range,
# e.g. 8-10) left out.
#   cmake -DEXE=... -DMPIEXEC=... -DNUMDIFF=... -DPRM=... -DWORKDIR=...
#         [-DRELATIVE_TOLERANCE=...] [-DEXCLUDE_FIELDS=...] -P compare_ranks.cmake
if(NOT DEFINED RELATIVE_TOLERANCE)
  set(RELATIVE_TOLERANCE 1e-10)
endif()
set(_exclude)
if(DEFINED EXCLUDE_FIELDS)
  set(_exclude -X 1:${EXCLUDE_FIELDS} -X 2:${EXCLUDE_FIELDS})
endif()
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
string(REGEX MATCHALL "\n *[0-9]" _rows "${_content}")
list(LENGTH _rows _n_rows)
if(_n_rows LESS 2)
  message(FATAL_ERROR "the statistics table has fewer than two rows:\n${_content}")
endif()
execute_process(COMMAND "${NUMDIFF}" -a 1e-12 -r ${RELATIVE_TOLERANCE} ${_exclude}
          -s " \t\n" "${_table1}" "${_table2}"
  RESULT_VARIABLE _code OUTPUT_VARIABLE _out)
if(NOT _code EQUAL 0)
  message(FATAL_ERROR "statistics differ between 1 and 2 ranks:\n${_out}")
endif()
message(STATUS "${_n_rows} rows of statistics agree on 1 and 2 ranks")
