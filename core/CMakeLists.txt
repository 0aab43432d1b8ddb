# pqh::core: the floating-point library (Eigen; GMP for certify()'s exact signs).
# Every .cpp under src/ (one folder level deep) belongs to the core; CONFIGURE_DEPENDS re-globs
# when a file is added, so a new source needs no edit here.
file(GLOB PQH_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp src/*/*.cpp)
add_library(pqh_core ${PQH_CORE_SOURCES})
add_library(pqh::core ALIAS pqh_core)
set_target_properties(pqh_core PROPERTIES EXPORT_NAME core OUTPUT_NAME pqh_core)
target_include_directories(pqh_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# GMP decides, exactly, the few orientation signs certify()'s float filter leaves open (src/certify).
target_link_libraries(pqh_core PUBLIC Eigen3::Eigen PRIVATE gmp $<BUILD_INTERFACE:pqh_warnings>)
target_compile_features(pqh_core PUBLIC cxx_std_20)
# The core's fixed-size kernels are compiled at -O3 in the default RelWithDebInfo build, as in
# Release: 18-20% fewer instructions, every answer bit for bit the same (x86-64 without -march has
# no FMA to contract into), 3-7% faster in the default algorithm (docs/benchmarks.md, "levers").
target_compile_options(pqh_core PRIVATE $<$<CONFIG:RelWithDebInfo>:-O3>)
if(PQH_MUTANT)
  # The gate's mutation check (ci/mutants) builds the core with one named mutant switched on.
  target_compile_definitions(pqh_core PRIVATE PQH_MUTANT_${PQH_MUTANT}=1)
endif()
