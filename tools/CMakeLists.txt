# The pqh command line and its support libraries.
find_package(nlohmann_json 3 REQUIRED)
find_package(Qhull REQUIRED)

# pqh::io: grasp JSON (nlohmann-json); kept out of the core, which depends on Eigen only.
# Built whenever tools, tests or fuzzers are (the parse fuzzer reads grasp JSON too).
add_library(pqh_io io/grasp_json.cpp)
add_library(pqh::io ALIAS pqh_io)
target_include_directories(pqh_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(pqh_io PUBLIC pqh_core PRIVATE nlohmann_json::nlohmann_json pqh_warnings)

# pqh::mesh: closed triangle meshes (OFF, OBJ, STL, PLY) read and checked by CGAL, and grasps sampled
# on them. CGAL stays inside io/mesh_read.cpp and io/mesh_surface.cpp, the only CGAL translation
# units of tools/; the reader's other stages (io/mesh_detail.h) include no CGAL.
find_package(CGAL REQUIRED)
add_library(pqh_mesh
  io/mesh.cpp
  io/mesh_records.cpp
  io/mesh_read.cpp
  io/mesh_soup.cpp
  io/mesh_surface.cpp
  io/mesh_measure.cpp
  io/mesh_grasp.cpp)
add_library(pqh::mesh ALIAS pqh_mesh)
target_include_directories(pqh_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(pqh_mesh PUBLIC pqh_core PRIVATE CGAL::CGAL pqh_warnings)

add_subdirectory(peer)
add_subdirectory(bench)

if(PQH_BUILD_TOOLS)
  find_package(CLI11 REQUIRED)
  add_executable(pqh
    pqh/main.cpp
    pqh/input.cpp
    pqh/stream.cpp
    pqh/cmd_quality.cpp
    pqh/cmd_exact.cpp
    pqh/cmd_check.cpp
    pqh/cmd_grasp.cpp
    pqh/cmd_bench.cpp
  )
  target_link_libraries(pqh PRIVATE pqh_core pqh_oracle pqh_io pqh_mesh pqh_qhull_peer pqh_bench
                        nlohmann_json::nlohmann_json CLI11::CLI11 pqh_warnings)
endif()
