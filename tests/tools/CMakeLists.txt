pqh_add_test(tools_grasp_json_test grasp_json_test.cpp LIBS pqh_io)
pqh_add_test(tools_qhull_peer_test qhull_peer_test.cpp LIBS pqh_qhull_peer)
add_test(NAME tools_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:pqh>)
set_tests_properties(tools_cli_test PROPERTIES LABELS "unit")
