# pqh::oracle: the exact library (CGAL, GMP, MPFR). CGAL headers stay in src/triangulation.cpp, the
# only CGAL translation unit (about 20 s to compile on 2 cores); the exact arithmetic is plain GMP.
find_package(CGAL REQUIRED)
add_library(pqh_oracle
  src/triangulation.cpp
  src/determinant.cpp
  src/exact_number.cpp
  src/hyperplane.cpp
  src/min_norm_exact.cpp
  src/exact_quality.cpp
  src/verify.cpp
  src/compare.cpp
)
add_library(pqh::oracle ALIAS pqh_oracle)
set_target_properties(pqh_oracle PROPERTIES EXPORT_NAME oracle OUTPUT_NAME pqh_oracle)
target_include_directories(pqh_oracle PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Dekker's exact product in src/determinant.cpp must not be contracted into fused multiply-adds.
target_compile_options(pqh_oracle PRIVATE -ffp-contract=off)
# Fuzz builds: libFuzzer learns from core/ (and tools/io), not from CGAL's templates or GMP, so the
# oracle gets no coverage instrumentation (the sanitizers, when on, still apply to it).
if(PQH_LIBFUZZER AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(pqh_oracle PRIVATE -fno-sanitize=fuzzer-no-link
    -fno-sanitize-coverage=func,bb,edge,indirect-calls,trace-pc,trace-pc-guard,inline-8bit-counters,inline-bool-flag,pc-table,trace-cmp,trace-div,trace-gep,stack-depth)
endif()
target_link_libraries(pqh_oracle PUBLIC pqh_core
                      PRIVATE gmpxx CGAL::CGAL $<BUILD_INTERFACE:pqh_warnings>)

# The oracle's speed benchmark (issue 4, item 5): not a test, run by hand.
if(PQH_BUILD_TOOLS)
  add_executable(pqh_oracle_bench bench/oracle_bench.cpp)
  target_link_libraries(pqh_oracle_bench PRIVATE pqh_oracle pqh_core pqh_warnings)
endif()
