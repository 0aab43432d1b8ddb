pqh_add_test(tools_grasp_json_test grasp_json_test.cpp LIBS pqh_io)
add_test(NAME tools_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:pqh>)
set_tests_properties(tools_cli_test PROPERTIES LABELS "unit")
