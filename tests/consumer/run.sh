#!/usr/bin/env bash
# Installs the built pqh into a temporary prefix, then configures, builds and runs a consumer.
set -euo pipefail
build=${1:?build dir} source=${2:?consumer source dir} compiler=${3:?c++ compiler}
cxx_flags=${4:-} linker_flags=${5:-}
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix/install" >/dev/null
cmake -S "$source/project" -B "$prefix/build" -DCMAKE_PREFIX_PATH="$prefix/install" \
  -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_EXE_LINKER_FLAGS="$linker_flags" >/dev/null
cmake --build "$prefix/build" >/dev/null
"$prefix/build/consumer"
