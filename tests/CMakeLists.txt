# GoogleTest unit tests mirroring core/, oracle/ and tools/, RapidCheck properties, corpus replay.
# tests/core and tests/oracle need no CMakeLists of their own: see pqh_add_tests_in below.
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# pqh_add_test(name source... LIBS lib... [LABEL label] [ENVIRONMENT var=value...]): one GoogleTest
# executable, registered test by test.
function(pqh_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "LIBS;ENVIRONMENT" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main pqh_warnings)
  target_compile_definitions(${name} PRIVATE PQH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABEL}" ENVIRONMENT "${ARG_ENVIRONMENT}")
endfunction()

# pqh_add_tests_in(folder LIBS ...): every *_test.cpp in a folder becomes one test executable named
# <folder>_<file>, so a new test file needs no edit here.
function(pqh_add_tests_in folder)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  foreach(source ${sources})
    get_filename_component(stem ${source} NAME_WE)
    pqh_add_test(${folder}_${stem} ${source} LIBS ${ARG_LIBS})
  endforeach()
endfunction()

pqh_add_tests_in(core LIBS pqh_core pqh_qhull_peer)
# White-box: the hull engine's own headers (header-only geometry).
target_include_directories(core_plane_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_include_directories(core_certify_orientation_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_include_directories(core_certify_rounding_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_include_directories(core_facet_plane_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
# The certificate's tests check its bounds in exact rationals.
target_link_libraries(core_certify_test PRIVATE gmpxx gmp)
target_link_libraries(core_certify_orientation_test PRIVATE gmpxx gmp)
target_link_libraries(core_certify_rounding_test PRIVATE gmpxx gmp)
target_link_libraries(core_facet_plane_test PRIVATE gmpxx gmp)
# The true-cone bracket is checked against exact qualities of finer pyramids.
target_link_libraries(core_cone_bracket_test PRIVATE pqh_oracle)
pqh_add_tests_in(oracle LIBS pqh_oracle pqh_core)
if(TARGET pqh_fuzz_support)
  pqh_add_tests_in(fuzz LIBS pqh_fuzz_support)
endif()
add_subdirectory(tools)
add_subdirectory(properties)
add_subdirectory(consumer)
if(TARGET pqh_fuzz_support)
  pqh_add_tests_in(regressions LIBS pqh_fuzz_support pqh_oracle pqh_core)
endif()
