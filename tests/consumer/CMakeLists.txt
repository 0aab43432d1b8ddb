# Installs pqh into a staging prefix and builds a separate project against find_package(pqh).
# The consumer gets this build's compile and link flags: static libraries built with the asan
# preset's sanitizers link only into a program that links their runtimes.
add_test(NAME consumer_find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}
                 ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
set_tests_properties(consumer_find_package PROPERTIES LABELS "integration" TIMEOUT 600)
