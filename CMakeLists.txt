cmake_minimum_required(VERSION 3.22)
project(pqh VERSION 0.1.0 LANGUAGES CXX)

# Options default on only when pqh is the top-level project (fmt's rule), so that a parent
# project that adds us as a subdirectory builds the libraries and nothing else.
set(PQH_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(PQH_TOP_LEVEL ON)
endif()
option(PQH_BUILD_TESTS "Build the GoogleTest and RapidCheck suites" ${PQH_TOP_LEVEL})
option(PQH_BUILD_TOOLS "Build the pqh command-line program" ${PQH_TOP_LEVEL})
option(PQH_BUILD_FUZZ "Build the fuzz targets (libFuzzer with clang, replay main otherwise)" ${PQH_TOP_LEVEL})
option(PQH_LIBFUZZER "Link fuzz targets with libFuzzer (the fuzz preset, clang only)" OFF)
option(PQH_WERROR "Treat warnings in pqh's own code as errors" OFF)
option(PQH_INSTALL "Generate the install and export rules" ${PQH_TOP_LEVEL})
# The Python module (python/): built when pybind11, Python's headers and numpy are found. Not with
# libFuzzer's instrumentation, which a Python process cannot load.
set(PQH_PYTHON_DEFAULT OFF)
if(PQH_TOP_LEVEL AND NOT PQH_LIBFUZZER)
  set(PQH_PYTHON_DEFAULT ON)
endif()
option(PQH_BUILD_PYTHON "Build the Python module when pybind11, python3-dev and numpy are found" ${PQH_PYTHON_DEFAULT})
set(PQH_MUTANT "" CACHE STRING "Compile-time mutant of the core for the gate's mutation check (empty: none)")

# ccache, where present, makes rebuilds of unchanged sources (mutants, other worktrees, CI on a
# machine that built before) cost a cache lookup.
find_program(PQH_CCACHE ccache)
if(PQH_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PQH_CCACHE})
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(GNUInstallDirs)

# Warnings for our own targets only; third-party headers come in as SYSTEM includes.
add_library(pqh_warnings INTERFACE)
target_compile_options(pqh_warnings INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wpedantic)
if(PQH_WERROR)
  target_compile_options(pqh_warnings INTERFACE -Werror)
endif()

if(PQH_BUILD_TESTS)
  enable_testing()  # before fuzz/, which registers corpus replays as tests
endif()

add_subdirectory(core)
add_subdirectory(oracle)
if(PQH_BUILD_TOOLS OR PQH_BUILD_TESTS OR PQH_BUILD_FUZZ)
  add_subdirectory(tools)
endif()
if(PQH_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(PQH_BUILD_PYTHON AND TARGET pqh_bench)  # the module runs batches on tools/bench's pool
  add_subdirectory(python)
endif()
if(PQH_BUILD_TESTS)
  add_subdirectory(tests)
endif()

if(PQH_INSTALL)
  include(CMakePackageConfigHelpers)
  install(TARGETS pqh_core pqh_oracle EXPORT pqhTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY core/include/pqh oracle/include/pqh DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT pqhTargets NAMESPACE pqh:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pqh)
  configure_package_config_file(cmake/pqhConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/pqhConfig.cmake
                                INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pqh)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pqhConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pqhConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/pqhConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pqh)
  if(PQH_BUILD_TOOLS)
    install(TARGETS pqh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()
