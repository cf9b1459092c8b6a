#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) into build/fuzz with clang, ASan and UBSan on every library
# they reach. --make-seeds also rewrites the generated seeds of the committed corpora (tests/fuzz/corpus).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
if command -v ccache >/dev/null && [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ]; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
fi
flags="-fsanitize=address,undefined -fsanitize=fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1"
cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DMMRL_BUILD_NATIVE=OFF -DMMRL_BUILD_TESTS=OFF -DMMRL_FUZZ=ON >/dev/null
cmake --build build/fuzz -j"$MMRL_JOBS"
if [ "${1:-}" = "--make-seeds" ]; then
  mkdir -p tests/fuzz/corpus/{bvh,database,onnx}
  build/fuzz/tests/fuzz/mmrl_fuzz_seeds tests/fuzz/corpus
fi
