#!/bin/bash -eu
# Builds pqh's fuzz targets with the engine's flags ($CXX, $CXXFLAGS, $LIB_FUZZING_ENGINE) and
# ships each target's seed corpus, zipped from corpus/<target>/.
cmake -S "$SRC/pqh" -B build -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_CXX_FLAGS="$CXXFLAGS" \
  -DPQH_BUILD_TESTS=OFF -DPQH_BUILD_TOOLS=OFF -DPQH_INSTALL=OFF \
  -DPQH_LIBFUZZER=ON -DPQH_FUZZ_ENGINE_FLAGS="$LIB_FUZZING_ENGINE"
cmake --build build -j"$(nproc)"
for binary in build/fuzz/fuzz_*; do
  target=${binary##*/fuzz_}
  cp "$binary" "$OUT/$target"
  if [ -d "$SRC/pqh/corpus/$target" ]; then
    (cd "$SRC/pqh/corpus/$target" && zip -q -r "$OUT/${target}_seed_corpus.zip" .)
  fi
done
