# Installs pqh into a staging prefix and builds a separate project against find_package(pqh).
add_test(NAME consumer_find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}
                 ${CMAKE_CXX_COMPILER})
set_tests_properties(consumer_find_package PROPERTIES LABELS "integration" TIMEOUT 600)
