# Dilatant: two-fluid finite-element model of submerged granular failures.
cmake_minimum_required(VERSION 3.13.4)

# Release unless the user asks otherwise (must precede deal.II's cache set-up,
# which would otherwise pick its own default, DebugRelease).
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()

find_package(deal.II 9.4 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})

# The code scales through p4est + Trilinos + MPI; without them it cannot run.
foreach(_feature MPI P4EST TRILINOS)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR
      "\nDilatant needs deal.II configured with ${_feature} "
      "(DEAL_II_WITH_${_feature}=ON), but the deal.II found in "
      "${DEAL_II_PATH} was built without it.\n"
      "On Debian 12 install the 'libdeal.ii-dev' package, which has MPI, p4est and Trilinos.\n")
  endif()
endforeach()

deal_ii_initialize_cached_variables()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

project(dilatant CXX)

file(GLOB_RECURSE DILATANT_LIBRARY_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM DILATANT_LIBRARY_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc)

# One library that holds the whole code ...
add_library(dilatant-core SHARED ${DILATANT_LIBRARY_SOURCES})
target_include_directories(dilatant-core PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(dilatant-core)

# ... and a thin executable.
add_executable(dilatant ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(dilatant dilatant-core)
deal_ii_setup_target(dilatant)

enable_testing()
add_subdirectory(tests)
