#!/bin/bash -eu
# Builds pqh's fuzz targets with the engine's flags ($CXX, $CXXFLAGS, $LIB_FUZZING_ENGINE) and
# ships each target's seed corpus, zipped from corpus/<target>/. The targets are the ones
# fuzz/CMakeLists.txt lists (fuzz-targets.txt in the build folder). ci/gate runs this script
# locally with the same variables (and PQH_CFLITE_BUILD, its build folder), so it cannot rot.
build=${PQH_CFLITE_BUILD:-build}
cmake -S "$SRC/pqh" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_CXX_FLAGS="$CXXFLAGS" \
  -DPQH_BUILD_TESTS=OFF -DPQH_BUILD_TOOLS=OFF -DPQH_INSTALL=OFF \
  -DPQH_LIBFUZZER=ON -DPQH_FUZZ_ENGINE_FLAGS="$LIB_FUZZING_ENGINE"
cmake --build "$build" --target pqh_fuzzers -j"$(nproc)"
while read -r target _; do
  cp "$build/fuzz/fuzz_$target" "$OUT/$target"
  if [ -d "$SRC/pqh/corpus/$target" ]; then
    # zip is in the base-builder image; python3's zipfile where it is not (a local gate run).
    if command -v zip >/dev/null; then
      (cd "$SRC/pqh/corpus/$target" && zip -q -r "$OUT/${target}_seed_corpus.zip" .)
    else
      (cd "$SRC/pqh/corpus/$target" && python3 -m zipfile -c "$OUT/${target}_seed_corpus.zip" ./*)
    fi
  fi
done <"$build/fuzz/fuzz-targets.txt"
