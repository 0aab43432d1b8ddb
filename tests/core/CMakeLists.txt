pqh_add_test(core_points_test points_test.cpp LIBS pqh_core)
pqh_add_test(core_wrench_test wrench_test.cpp LIBS pqh_core)
pqh_add_test(core_objects_test objects_test.cpp LIBS pqh_core)
