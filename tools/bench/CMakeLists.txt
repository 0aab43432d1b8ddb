# pqh::bench: the paper's experiments against qhull (issue 6), the batch API and the report writers.
add_library(pqh_bench
  batch.cpp
  stats.cpp
  generators.cpp
  check.cpp
  runner.cpp
  summary.cpp
  experiments.cpp
  throughput.cpp
  report.cpp
  markdown.cpp
  plot.cpp
  meshes.cpp
  threshold.cpp
)
add_library(pqh::bench ALIAS pqh_bench)
target_include_directories(pqh_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(pqh_bench PUBLIC pqh_core pqh_oracle pqh_qhull_peer nlohmann_json::nlohmann_json
                      Threads::Threads PRIVATE pqh_mesh pqh_warnings)
# The meshes experiment's default folder (pqh bench --meshes DIR overrides it).
target_compile_definitions(pqh_bench PUBLIC PQH_MESH_DIR="${PROJECT_SOURCE_DIR}/corpus/meshes")
