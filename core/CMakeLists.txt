# pqh::core: the floating-point library (Eigen only).
add_library(pqh_core
  src/status.cpp
  src/points.cpp
  src/wrench.cpp
  src/objects.cpp
  src/algorithm.cpp
)
add_library(pqh::core ALIAS pqh_core)
set_target_properties(pqh_core PROPERTIES EXPORT_NAME core OUTPUT_NAME pqh_core)
target_include_directories(pqh_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pqh_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:pqh_warnings>)
target_compile_features(pqh_core PUBLIC cxx_std_20)
if(PQH_MUTANT)
  # The gate's mutation check (ci/mutants) builds the core with one named mutant switched on.
  target_compile_definitions(pqh_core PRIVATE PQH_MUTANT_${PQH_MUTANT}=1)
endif()
