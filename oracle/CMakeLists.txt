# pqh::oracle: the exact library (CGAL, GMP, MPFR). CGAL headers stay in src/*.cpp.
find_package(CGAL REQUIRED)
add_library(pqh_oracle
  src/orientation.cpp
)
add_library(pqh::oracle ALIAS pqh_oracle)
set_target_properties(pqh_oracle PROPERTIES EXPORT_NAME oracle OUTPUT_NAME pqh_oracle)
target_include_directories(pqh_oracle PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pqh_oracle PUBLIC pqh_core PRIVATE CGAL::CGAL $<BUILD_INTERFACE:pqh_warnings>)
