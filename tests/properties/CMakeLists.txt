# RapidCheck properties (RC_GTEST_PROP). Rerun a failure with RC_PARAMS="seed=N" as it prints.
pqh_add_test(properties_points_test points_properties.cpp LIBS pqh_core rapidcheck rapidcheck_gtest)
