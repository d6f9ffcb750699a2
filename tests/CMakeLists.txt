# Unit tests (a .cc linked against the library) and application tests
# (a .prm run by the dilatant executable), both through deal.II's harness:
# each test's output is compared with its .output file by numdiff.
add_subdirectory(unit)
add_subdirectory(app)

# The generated parameter reference must match what the executable declares.
find_program(DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3)
  add_test(NAME doc.parameters_up_to_date
    COMMAND ${CMAKE_SOURCE_DIR}/scripts/make-parameter-doc --check
            $<TARGET_FILE:dilatant>)
endif()

# The executable itself on broken input files: exit code 2, a message naming
# the file and the fault, no output directory (see cmake/check_rejected.cmake).
file(GLOB _invalid_files ${CMAKE_CURRENT_SOURCE_DIR}/invalid/*.prm)
foreach(_prm ${_invalid_files})
  get_filename_component(_name ${_prm} NAME_WE)
  add_test(NAME invalid/${_name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:dilatant> -DPRM=${_prm}
            -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/invalid/${_name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_rejected.cmake)
endforeach()

# Every scene the repository ships passes --validate (entries renamed or
# removed in the code show up here).
file(GLOB _scenes ${CMAKE_SOURCE_DIR}/prm/*.prm ${CMAKE_SOURCE_DIR}/prm/*/*.prm
     ${CMAKE_SOURCE_DIR}/benchmarks/*/*.prm)
foreach(_prm ${_scenes})
  file(RELATIVE_PATH _name ${CMAKE_SOURCE_DIR} ${_prm})
  add_test(NAME scenes/${_name} COMMAND $<TARGET_FILE:dilatant> --validate ${_prm}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()

# Valid input whose run cannot finish: exit code 1, the cause named, the
# last good state on disk (see cmake/check_failed_run.cmake).
file(GLOB _failing_files ${CMAKE_CURRENT_SOURCE_DIR}/failing/*.prm)
foreach(_prm ${_failing_files})
  get_filename_component(_name ${_prm} NAME_WE)
  add_test(NAME failing/${_name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:dilatant> -DPRM=${_prm}
            -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/failing/${_name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_failed_run.cmake)
endforeach()

# Observed order of BDF1 and BDF2 on the start-up of a channel flow.
add_test(NAME verification/time_order
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-time-order)
set_tests_properties(verification/time_order PROPERTIES
  ENVIRONMENT "DILATANT_BUILD_DIR=${CMAKE_BINARY_DIR}")

# The same scene on 1 and 2 ranks writes the same statistics table.
find_program(NUMDIFF_EXECUTABLE numdiff)
add_test(NAME mpi/statistics_agree_on_1_and_2_ranks
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:dilatant>
          -DMPIEXEC=${DEAL_II_MPIEXEC} -DNUMDIFF=${NUMDIFF_EXECUTABLE}
          -DPRM=${CMAKE_CURRENT_SOURCE_DIR}/app/tank_with_outlet.prm
          -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/mpi/statistics_agree
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/compare_ranks.cmake)

# The loose Rondon column on an adaptive mesh: the same meshes, volumes,
# probes and front on 1 and 2 ranks to 1e-3. The iteration counts (fields
# 8-10) are left out: run to run, the 2-rank round-off can tip a line-search
# halving or a refactorisation one way or the other.
add_test(NAME mpi/rondon_loose_adaptive_agrees_on_1_and_2_ranks
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:dilatant>
          -DMPIEXEC=${DEAL_II_MPIEXEC} -DNUMDIFF=${NUMDIFF_EXECUTABLE}
          -DPRM=${CMAKE_CURRENT_SOURCE_DIR}/app/rondon_loose_reduced_adaptive.prm
          -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/mpi/rondon_loose_adaptive_agrees
          -DRELATIVE_TOLERANCE=1e-3 -DEXCLUDE_FIELDS=8-10
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/compare_ranks.cmake)
# The longest test (two runs, about 4 minutes): started first.
set_tests_properties(mpi/rondon_loose_adaptive_agrees_on_1_and_2_ranks
  PROPERTIES COST 10000)
