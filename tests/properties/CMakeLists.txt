# RapidCheck properties (RC_GTEST_PROP). ctest runs them with a fixed seed, so CI is reproducible;
# a campaign varies it: RC_PARAMS="seed=N max_success=1000" build/default/tests/properties/...
# RapidCheck prints the seed and the shrunk counterexample of any failure.
set(PQH_RC_PARAMS "seed=20261213" CACHE STRING "RC_PARAMS for the property tests under ctest")
pqh_add_test(properties_points_test points_properties.cpp LIBS pqh_core rapidcheck rapidcheck_gtest
             LABEL property ENVIRONMENT "RC_PARAMS=${PQH_RC_PARAMS}")
pqh_add_test(properties_quality_test quality_properties.cpp LIBS pqh_core pqh_oracle rapidcheck rapidcheck_gtest
             LABEL property ENVIRONMENT "RC_PARAMS=${PQH_RC_PARAMS}")
