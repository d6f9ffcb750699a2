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
