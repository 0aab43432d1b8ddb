# libFuzzer targets. With the fuzz preset (clang, PQH_LIBFUZZER=ON) each links libFuzzer; otherwise
# each links replay_main.cpp, so gcc, gdb and valgrind run every corpus file and ctest replays them.
set(PQH_FUZZ_ENGINE_FLAGS "-fsanitize=fuzzer" CACHE STRING "Link flags of the fuzzing engine")

add_library(pqh_fuzz_support STATIC codec.cpp degeneracy.cpp differential.cpp)
target_include_directories(pqh_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pqh_fuzz_support PUBLIC pqh_core pqh_oracle PRIVATE pqh_warnings)
if(NOT PQH_LIBFUZZER)
  add_library(pqh_fuzz_replay STATIC replay_main.cpp)
  target_link_libraries(pqh_fuzz_replay PRIVATE pqh_warnings)
endif()

# pqh_add_fuzzer(name [DEGENERACY_MUTATOR] LIBS ...): fuzz/<name>.cpp, replayed over corpus/<name>/
# by ctest. DEGENERACY_MUTATOR adds the custom mutator (libFuzzer builds only: it calls LLVMFuzzerMutate).
function(pqh_add_fuzzer name)
  cmake_parse_arguments(ARG "DEGENERACY_MUTATOR" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} ${name}.cpp)
  if(ARG_DEGENERACY_MUTATOR AND PQH_LIBFUZZER)
    target_sources(fuzz_${name} PRIVATE degeneracy_mutator.cpp)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE pqh_fuzz_support ${ARG_LIBS} pqh_warnings)
  if(PQH_LIBFUZZER)
    # ClusterFuzzLite passes its engine in $LIB_FUZZING_ENGINE; the fuzz preset uses libFuzzer.
    separate_arguments(engine UNIX_COMMAND "${PQH_FUZZ_ENGINE_FLAGS}")
    target_link_options(fuzz_${name} PRIVATE ${engine})
  else()
    target_link_libraries(fuzz_${name} PRIVATE pqh_fuzz_replay)
  endif()
  if(PQH_BUILD_TESTS AND NOT PQH_LIBFUZZER)
    add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name} ${PROJECT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS "replay")
  endif()
endfunction()

pqh_add_fuzzer(parse LIBS pqh_io)
pqh_add_fuzzer(quality_diff DEGENERACY_MUTATOR)
pqh_add_fuzzer(lemmas DEGENERACY_MUTATOR)
pqh_add_fuzzer(grasp_diff)
# mesh_parse: bytes as OFF, OBJ, STL and PLY through the mesh reader (tools/io/mesh.cpp).
pqh_add_fuzzer(mesh_parse LIBS pqh_mesh)

# Encodes qhull point files as codec.h bytes for the geometric targets' seed corpora.
if(NOT PQH_LIBFUZZER)
  add_executable(fuzz_encode_seed encode_seed.cpp)
  target_link_libraries(fuzz_encode_seed PRIVATE pqh_fuzz_support pqh_warnings)
endif()
