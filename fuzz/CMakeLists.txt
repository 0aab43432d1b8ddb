# libFuzzer targets. With a fuzz preset (clang, PQH_LIBFUZZER=ON) each links libFuzzer; otherwise
# each links replay_main.cpp, so gcc, gdb and valgrind run every corpus file and ctest replays them.
set(PQH_FUZZ_ENGINE_FLAGS "-fsanitize=fuzzer" CACHE STRING "Link flags of the fuzzing engine")

# Coverage feedback comes from core/ and tools/io only: the harness, the mutator and the oracle
# (oracle/CMakeLists.txt) are compiled without coverage instrumentation, so libFuzzer does not keep
# inputs for paths through the checks or through CGAL's templates.
set(PQH_FUZZ_NO_COVERAGE "")
if(PQH_LIBFUZZER AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(PQH_FUZZ_NO_COVERAGE -fno-sanitize=fuzzer-no-link
      -fno-sanitize-coverage=func,bb,edge,indirect-calls,trace-pc,trace-pc-guard,inline-8bit-counters,inline-bool-flag,pc-table,trace-cmp,trace-div,trace-gep,stack-depth)
endif()

# fuzz-fast drops comparison tracing (-fno-sanitize-coverage=trace-cmp): in the geometry it traces
# loop indices, at a fifth of an execution. The parsers compare bytes with keywords, and there it
# feeds libFuzzer's dictionary, so they keep it.
option(PQH_FUZZ_PARSER_TRACE_CMP "Trace comparisons in the parsers (core/src/points.cpp, tools/io)" OFF)
if(PQH_FUZZ_PARSER_TRACE_CMP AND PQH_LIBFUZZER AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(pqh_io PRIVATE -fsanitize-coverage=trace-cmp)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/core/src/points.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/core
                              PROPERTIES COMPILE_OPTIONS -fsanitize-coverage=trace-cmp)
endif()

add_library(pqh_fuzz_support STATIC codec.cpp degeneracy.cpp differential.cpp)
target_include_directories(pqh_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pqh_fuzz_support PUBLIC pqh_core pqh_oracle PRIVATE pqh_warnings)
target_compile_options(pqh_fuzz_support PRIVATE ${PQH_FUZZ_NO_COVERAGE})
if(PQH_LIBFUZZER)
  # Fuzzing samples the exact oracle (differential.h, sampled_checks()); replay builds check all
  # unless PQH_FUZZ_EXACT_EVERY says otherwise.
  target_compile_definitions(pqh_fuzz_support PRIVATE PQH_FUZZ_SAMPLE_EXACT=1)
endif()
if(NOT PQH_LIBFUZZER)
  add_library(pqh_fuzz_replay STATIC replay_main.cpp)
  target_link_libraries(pqh_fuzz_replay PRIVATE pqh_warnings)
endif()

# `pqh_fuzzers` builds every target and nothing else (the fuzz presets' build target), and
# fuzz-targets.txt in the build folder lists them, one a line: ci/gate and .clusterfuzzlite/build.sh
# read it, so a target joins the smoke, the campaign and the ClusterFuzzLite build by its
# pqh_add_fuzzer() line alone.
add_custom_target(pqh_fuzzers)
set(PQH_FUZZ_TARGET_LIST ${CMAKE_CURRENT_BINARY_DIR}/fuzz-targets.txt)
file(WRITE ${PQH_FUZZ_TARGET_LIST} "")

# pqh_add_fuzzer(name [DEGENERACY_MUTATOR] [MAX_LEN n] LIBS ...): fuzz/<name>.cpp, replayed over
# corpus/<name>/ by ctest. DEGENERACY_MUTATOR adds the custom mutator (libFuzzer builds only: it
# calls LLVMFuzzerMutate). MAX_LEN is libFuzzer's -max_len for the gate's runs (0: libFuzzer's own).
function(pqh_add_fuzzer name)
  cmake_parse_arguments(ARG "DEGENERACY_MUTATOR" "MAX_LEN" "LIBS" ${ARGN})
  add_executable(fuzz_${name} ${name}.cpp)
  if(ARG_DEGENERACY_MUTATOR AND PQH_LIBFUZZER)
    target_sources(fuzz_${name} PRIVATE degeneracy_mutator.cpp)
  endif()
  target_compile_options(fuzz_${name} PRIVATE ${PQH_FUZZ_NO_COVERAGE})
  target_link_libraries(fuzz_${name} PRIVATE pqh_fuzz_support ${ARG_LIBS} pqh_warnings)
  if(PQH_LIBFUZZER)
    # ClusterFuzzLite passes its engine in $LIB_FUZZING_ENGINE; the fuzz presets use libFuzzer.
    separate_arguments(engine UNIX_COMMAND "${PQH_FUZZ_ENGINE_FLAGS}")
    target_link_options(fuzz_${name} PRIVATE ${engine})
  else()
    target_link_libraries(fuzz_${name} PRIVATE pqh_fuzz_replay)
  endif()
  add_dependencies(pqh_fuzzers fuzz_${name})
  if(NOT ARG_MAX_LEN)
    set(ARG_MAX_LEN 0)
  endif()
  file(APPEND ${PQH_FUZZ_TARGET_LIST} "${name} ${ARG_MAX_LEN}\n")
  if(PQH_BUILD_TESTS AND NOT PQH_LIBFUZZER)
    add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name} ${PROJECT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS "replay")
  endif()
endfunction()

# MAX_LEN: codec.h's largest set is 2 + 8 * 6 * 24 = 1154 bytes (raw doubles, d = 6, n = 24); the
# grasp target reads 15 bytes.
pqh_add_fuzzer(parse LIBS pqh_io)
pqh_add_fuzzer(quality_diff DEGENERACY_MUTATOR MAX_LEN 1154)
pqh_add_fuzzer(lemmas DEGENERACY_MUTATOR MAX_LEN 1154)
pqh_add_fuzzer(grasp_diff MAX_LEN 64)
# The differential targets' corpora once more, checked as the fuzzing loop checks an execution
# whose hash skips the exact oracle: sets of n <= 8 get everything, the others no exact Q, only
# one algorithm's verify() and check_hull() plus the checks of every execution (differential.h).
# A wrong certificate must fail here too (ci/mutants: certify_unscale_exponent).
if(PQH_BUILD_TESTS AND NOT PQH_LIBFUZZER)
  foreach(name quality_diff grasp_diff)
    add_test(NAME fuzz_replay_${name}_without_exact_q COMMAND fuzz_${name} ${PROJECT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_replay_${name}_without_exact_q PROPERTIES LABELS "replay"
                         ENVIRONMENT "PQH_FUZZ_EXACT_EVERY=1000000007")
  endforeach()
endif()
# mesh_parse: bytes as OFF, OBJ, STL and PLY through the mesh reader (tools/io/mesh*.cpp).
pqh_add_fuzzer(mesh_parse LIBS pqh_mesh)

# Encodes qhull point files as codec.h bytes for the geometric targets' seed corpora.
if(NOT PQH_LIBFUZZER)
  add_executable(fuzz_encode_seed encode_seed.cpp)
  target_link_libraries(fuzz_encode_seed PRIVATE pqh_fuzz_support pqh_warnings)
endif()

# Runs the four core algorithms alone over decoded corpus files, for `ci/profile --corpus-ab`.
if(NOT PQH_LIBFUZZER)
  add_executable(fuzz_core_replay core_replay.cpp)
  target_link_libraries(fuzz_core_replay PRIVATE pqh_fuzz_support pqh_fuzz_replay pqh_warnings)
endif()
