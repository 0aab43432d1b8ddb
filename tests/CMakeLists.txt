# GoogleTest unit tests mirroring core/, oracle/ and tools/, RapidCheck properties, corpus replay.
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# pqh_add_test(name source... LIBS lib...): one GoogleTest executable registered test by test.
function(pqh_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main pqh_warnings)
  target_compile_definitions(${name} PRIVATE PQH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
endfunction()

add_subdirectory(core)
add_subdirectory(oracle)
add_subdirectory(tools)
add_subdirectory(properties)
add_subdirectory(consumer)
