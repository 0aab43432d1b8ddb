# pqh::qhull_peer: the real qhull (libqhull_r), the peer every benchmark and test compares against.
add_library(pqh_qhull_peer qhull_peer.cpp)
add_library(pqh::qhull_peer ALIAS pqh_qhull_peer)
target_include_directories(pqh_qhull_peer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pqh_qhull_peer PUBLIC pqh_core PRIVATE Qhull::qhull_r pqh_warnings)
